-- One rail line of ttb.approach_track on the embankment only (rail, pads,
-- sleepers, ballast and subgrade, the paper's track values), under one
-- static wheel load P at x_P: for the test of the static rail deflection
-- against the beam on an elastic foundation (approach_static.sh).
local approach = require "ttb.approach_track"

local MODES = 64

local p = params {
  L_t  = { 24,       "m",     "length of the line (pinned at both ends)" },
  x_P  = { 12,       "m",     "position of the load" },
  P    = { 1e5,      "N",     "wheel load (downward)" },
  E_r  = { 2.059e11, "Pa",    "rail Young's modulus" },
  I_r  = { 3.217e-5, "m^4",   "rail second moment of area" },
  mu_r = { 60.64,    "kg/m",  "rail mass per length" },
  l_s  = { 0.6,      "m",     "sleeper spacing" },
  m_s  = { 125.5,    "kg",    "sleeper mass per rail seat" },
  m_ba = { 531.4,    "kg",    "ballast mass per rail seat" },
  k_p  = { 6.5e7,    "N/m",   "rail pad stiffness per rail seat" },
  k_b  = { 1.3775e8, "N/m",   "ballast stiffness per rail seat" },
  k_g  = { 7.75e7,   "N/m",   "ballast-subgrade stiffness per rail seat" },
}

local line = approach.layered {
  name = "T", x_a = 0, x_b = p.L_t, modes = MODES, l_s = p.l_s,
  rail = { EI = p.E_r * p.I_r, mu = p.mu_r }, sleeper = { m = p.m_s }, ballast = { m = p.m_ba },
  rail_sleeper = { k = p.k_p, c = 0 }, sleeper_ballast = { k = p.k_b, c = 0 },
  supports = { { from = 0, to = p.L_t, k = p.k_g, c = 0 } },
}
load(-p.P, line:rail_w(p.x_P))

duration(1e-3)

for _, d in ipairs { 0, 1, 2, 3 } do
  output("w_" .. d, line:rail_w(p.x_P + d), "m")
end
