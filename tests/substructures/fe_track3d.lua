-- A 3D track of finite elements (ttb.fe_track's fe.track3d) over a bridge of
-- two deck lines with their own properties, under two standing loads, one on
-- each rail: for test_fe_track3d, which rebuilds the same substructure
-- through the runtime's C interface with these values set by hand and
-- compares the generated model's right-hand side, static equilibrium and
-- outputs with it (the layout numbers b_r, b_b, the properties' order, I_s,
-- the lines of :rail(s) and :deck(j, s) through the generator).
local fe = require "ttb.fe_track"
local p = params {
  EI = { 6.4e6, "N m^2" }, mu = { 60, "kg/m" },
  k_p = { 1.2e8, "N/m" }, c_p = { 5e4, "N s/m" }, m_s = { 250, "kg" }, I_s = { 140, "kg m^2" },
  k_b = { 2.4e8, "N/m" }, c_b = { 6e4, "N s/m" }, m_b = { 480, "kg" },
  k_f = { 6.5e7, "N/m" }, c_f = { 3e4, "N s/m" }, k_w = { 7.8e7, "N/m" }, c_w = { 8e4, "N s/m" },
  EI_R = { 2e9, "N m^2" }, EI_L = { 3e9, "N m^2" }, mu_d = { 6000, "kg/m" },
  k_d = { 1e9, "N/m" }, c_d = { 1e5, "N s/m" }, k_dL = { 9e8, "N/m" },
  P_R = { 8e4, "N" }, P_L = { 5e4, "N" },
}
local track = fe.track3d {
  name = "track", from = 0, to = 12, l_s = 0.6, rail_per_bay = 2, ends = "pinned", g = 9.81,
  b_r = 0.75, b_b = 0.9,
  rail = { EI = p.EI, mu = p.mu, damping = { a = 0.5, b = 2e-5 } },
  pad = { k = p.k_p, c = p.c_p }, sleeper = { m = p.m_s, I = p.I_s },
  ballast = { m = p.m_b, k = p.k_b, c = p.c_b, k_w = p.k_w, c_w = p.c_w },
  subgrade = { k = p.k_f, c = p.c_f },
  bridges = { { from = 3, to = 9, layout = "bed", mu = p.mu_d, k = p.k_d, c = p.c_d,
                damping = { a = 0.3, b = 1e-3 },
                right = { EI = p.EI_R }, left = { EI = p.EI_L, k = p.k_dL, damping = { a = 0.2, b = 2e-3 } } } },
}
load(-p.P_R, track:rail(1):w(5.1))
load(-p.P_L, track:rail(-1):w(6.45))
output("deck_R", track:deck(1, 1):w(6), "m")
output("deck_L", track:deck(1, -1):w(6), "m")
output("rail_L", track:rail(-1):w(6.45), "m")
output("rail_R_acc", ddot(track:rail(1):w(5.1)), "m/s^2")
duration(1)
