-- The simply supported span of `ttb check` (docs/check.md), shared by the
-- moving-force model (models/hslm_bridge.lua) and the coupled HSLM-A trains
-- (models/hslm_coupled.lua):
--   coordinates: the deck's modal coordinates q_1 .. q_5 (ttb.beam: Euler-
--   Bernoulli, sine modes, omega_i = (i pi / L)^2 sqrt(EI / mu)), every mode
--   with the damping ratio zeta:
--     T = 1/2 mu sum q_i'^2,  V = 1/2 EI sum (i pi / L)^4 q_i^2,
--     D = sum zeta mu omega_i q_i'^2;
--   mode i is on when i <= modes: the trains see the modal coordinates
--   on_i q_i (on_i = [i <= modes], a parameter-only factor), so a mode that is
--   off gets no force, stays at rest and costs no integration accuracy.
-- The run starts at rest with the first axle at the left support and ends
-- half a first-mode period after the last axle (length behind the first) has
-- left the span: t_end = (length + L) / v + pi / omega_1.
-- Outputs: deflection and acceleration at midspan and the quarter points
-- (downward deflection is negative); reports n0 and the train's length.
local beam = require "ttb.beam"

local hslm_span = {}

hslm_span.MODES = 5 -- the most modes a check can ask for (EN 1991-2 6.4.6.1.1(7): up to
                    -- max(30 Hz, 1.5 n_0, n_3), so 5 modes reach 30 Hz down to n_0 = 1.2 Hz)

-- Returns { p (the parameters L, EI, mu, zeta, modes, v), beam (the deck, its
-- energies included), modal (the beam seen by the trains: q_i replaced by on_i q_i) }.
function hslm_span.new()
  local p = params {
    L     = { 20,      "m",     "span" },
    EI    = { 1.4e10,  "N m^2", "bending stiffness" },
    mu    = { 15000,   "kg/m",  "mass per length" },
    zeta  = { 0.015,   "1",     "damping ratio of every mode" },
    modes = { 3,       "1",     "modes in use (1 to 5): mode i is on when i <= modes" },
    v     = { 60,      "m/s",   "speed" },
  }
  local b = beam.simply_supported { name = "deck", L = p.L, EI = p.EI, mu = p.mu,
                                    zeta = p.zeta, modes = hslm_span.MODES }
  include(b)
  local modal = setmetatable({ q = {} }, { __index = b })
  for i = 1, hslm_span.MODES do modal.q[i] = span(p.modes, i - 0.5, hslm_span.MODES + 0.5) * b.q[i] end
  return { p = p, beam = b, modal = modal }
end

-- The run's duration, reports and outputs for a train of the given length
-- (first to last axle, a number or a parameter expression).
function hslm_span.finish(s, length)
  local p, b = s.p, s.beam
  duration((length + p.L) / p.v + pi / b:omega(1))
  report("n0", b:omega(1) / (2 * pi), "Hz")
  report("train_length", length, "m")
  for _, point in ipairs { { "q1", 1 / 4 }, { "mid", 1 / 2 }, { "q3", 3 / 4 } } do
    local w = b:w(point[2] * p.L)
    output("disp_" .. point[1], w, "m")
    output("acc_" .. point[1], ddot(w), "m/s^2")
  end
end

return hslm_span
