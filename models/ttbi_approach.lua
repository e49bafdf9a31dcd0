-- The paper's train and bridges with approach track and unilateral Hertz
-- contact (docs/bridges.md "Approach track", "Unilateral contact").
--
-- As models/ttbi_unilateral.lua (the paper's car, two simply supported
-- bridge beams of span L in the magnetic field, 4 sine modes each, the
-- nonlinear Hertz contact P = C_H delta^(3/2) that lets a wheel lift off),
-- except the track: per side one line of rail, sleeper and ballast layers
-- from -L_a to L + L_a in MODES sine modes of the line (ttb.approach_track),
-- on the subgrade (k_g, c_g per rail seat) over the approaches and on the
-- bridge beam (the paper's k_f, c_f) over the span, so that the wheels run
-- onto and off the bridge over a continuous rail instead of the paper's
-- rails pinned at the abutments with rigid ground beyond.
-- Bridge beam s (ttb.beam, the paper's C.22): w_b(x) = sum_j sqrt(2/L)
-- sin(j pi x/L) beta_j, T, V as in ttb.beam plus the field's
-- 1/2 kappa_m sum (j pi/L)^2 beta_j^2 (ttb.magnetic), D = 1/2 c_bb sum beta_j'^2,
-- c_bb = 2 xi_b mu_b omega_b1 (paper eq. 7).
-- The front wheelset starts at x_0 and the run ends when the rear one is
-- 5 m past the bridge (ttb.ttbi.approach_layout).
local ttbi = require "ttb.ttbi.system"
local layout = require "ttb.ttbi.approach_layout"
local beam = require "ttb.beam"
local magnetic = require "ttb.magnetic"

-- sine modes of every layer of each line (docs/bridges.md: convergence);
-- ttb run ttbi_approach --arg MODES=32
local MODES = arg("MODES", 24, "sine modes of every layer of each line")
if math.type(MODES) ~= "integer" or MODES < 1 or MODES > 256 then
  fail("argument MODES: a whole number of modes from 1 to 256")
end

local p = ttbi.parameters()
for name, value in pairs(layout.parameters()) do p[name] = value end

local function bridges(q)
  local under = {}
  for _, s in ipairs { 1, -1 } do
    local I_b = s == 1 and q.I_bR or q.I_bL
    local b = beam.simply_supported { name = "bridge_" .. (s == 1 and "R" or "L"), L = q.L,
                                      EI = q.E_b * I_b, mu = q.mu_b, modes = 4 }
    include(b)
    for j = 1, 4 do spring(0, 2 * q.xi_b * q.mu_b * b:omega(1), b.q[j]) end
    magnetic.field(b, { H_m = q.H_m, E = q.E_b, h = q.h_mag, nu = q.nu_b })
    b.I_b = I_b
    under[s] = b
  end
  return under
end

ttbi.assemble(p, ttbi.unilateral_contact(p), layout.new(MODES, bridges))
output("x1", p.x_0 + p.v * t, "m")
