-- The paper's train on rails that run on over the embankment, over a bridge
-- given by its modes (docs/bridges.md): a continuous beam over several
-- spans from `ttb bridge-modes`, or any deck from a finite-element program,
--   ttb bridge-modes --spans 25,25 --EI 7.7e10 --mu 36000 --out out/two_spans
--   ttb run models/ttbi_modal.lua --modes bridge=out/two_spans/modes.csv,out/two_spans/shapes.csv
--
-- As models/ttbi_approach.lua (the paper's car, unilateral Hertz contact,
-- per side one line of rail, sleeper and ballast layers from -L_a to
-- L + L_a in MODES sine modes, on the subgrade over the approaches and on
-- the deck over 0 <= x <= L), except the bridge: one deck under both rail
-- lines R and L in BRIDGE_MODES modes (ttb.modal_bridge),
--   w_s(x, t) = sum_j phi_s,j(x) beta_j(t),
--   T = 1/2 sum m_j beta_j'^2, V = 1/2 sum m_j omega_j^2 beta_j^2,
--   D = 1/2 sum 2 zeta_j m_j omega_j beta_j'^2,
-- the frequencies, modal masses, damping ratios and shapes given at run time
-- (--modes); without them the deck is rigid. L is the deck's whole length
-- (the last support); midspan_right and midspan_left report the deck under
-- each line at x_w (default 12.5 m: the middle of the first of two 25 m
-- spans), deck_37_5 the deck under line R at 37.5 m (the middle of the
-- second). No magnetic field, no Table 5 reports (they belong to the
-- paper's beam).
local ttbi = require "ttb.ttbi.system"
local layout = require "ttb.ttbi.approach_layout"
local modal = require "ttb.modal_bridge"

local MODES = 24        -- sine modes of every layer of each line
local BRIDGE_MODES = 8  -- modes of the deck

local p = ttbi.parameters()
for name, value in pairs(layout.parameters()) do p[name] = value end
local pc = params {
  x_w = { 12.5, "m", "where the deck's deflection is reported (midspan_*)" },
}

local b = modal.bridge { name = "bridge", modes = BRIDGE_MODES, lines = { "R", "L" } }
include(b)

local function deck()
  local under = {}
  for _, s in ipairs { 1, -1 } do
    local line = b:line(s == 1 and "R" or "L")
    under[s] = { modes = BRIDGE_MODES, x_w = pc.x_w, w = function(_, x) return line:w(x) end }
  end
  return under
end

ttbi.assemble(p, ttbi.unilateral_contact(p), layout.new(MODES, deck))
output("x1", p.x_0 + p.v * t, "m")
output("deck_37_5", b:line("R"):w(37.5), "m")
