-- Two simply supported beams (ttb.beam, 3 sine modes each) with Rayleigh
-- damping C = a M + b K and nothing else: "F" from two frequencies and a
-- ratio (f1, f2, zr), "C" from the coefficients (a, b); and a bridge given
-- by 2 modes (ttb.modal_bridge "M", its own ratios zeta_j 0) with the
-- coefficients (a, b). All modes are uncoupled; their coordinates are
-- outputs. For test_rayleigh_beam.
local beam = require "ttb.beam"
local modal = require "ttb.modal_bridge"
local p = params {
  L  = { 30,   "m",     "span" },
  EI = { 2e10, "N m^2", "bending stiffness" },
  mu = { 1e4,  "kg/m",  "mass per length" },
  f1 = { 2,    "Hz",    "first frequency of beam F's Rayleigh damping" },
  f2 = { 20,   "Hz",    "second frequency of beam F's Rayleigh damping" },
  zr = { 0.02, "1",     "damping ratio of beam F at f1 and f2" },
  a  = { 0.3,  "1/s",   "beam C's mass-proportional coefficient" },
  b  = { 2e-4, "s",     "beam C's stiffness-proportional coefficient" },
}
local damping = { F = { f1 = p.f1, f2 = p.f2, zeta = p.zr }, C = { a = p.a, b = p.b } }
for _, name in ipairs { "F", "C" } do
  local bm = beam.simply_supported { name = name, L = p.L, EI = p.EI, mu = p.mu, modes = 3,
                                     rayleigh = damping[name] }
  include(bm)
  for i = 1, 3 do output(name .. "_q" .. i, bm.q[i], "m^1.5") end
end
local bridge = modal.bridge { name = "M", modes = 2, lines = { "R" },
                             defaults = { f = 3, m = 2e5, zeta = 0 }, rayleigh = { a = p.a, b = p.b } }
include(bridge)
for j = 1, 2 do output("M_b" .. j, bridge.q[j], "m") end
duration(2)
