-- A quarter car (body m_b on the suspension k_s, c_s over a wheel m_w) crossing
-- a simply supported beam of finite elements (ttb.fe_track's fe.beam) on a
-- linearised contact spring k_H, for test_fit_fe: the fitted parameters are
-- the vehicle's (the beam's EI, mu and damping enter its assembly and cannot
-- be fitted, docs/fit.md).
--   T = 1/2 m_b yb'^2 + 1/2 m_w yw'^2
--   V = 1/2 k_s (yb - yw)^2 + 1/2 k_H (yw - w(v t))^2 + g (m_b yb + m_w yw)
--   D = 1/2 c_s (yb' - yw')^2
-- with the beam M u'' + C u' + K u = f_g + N(v t) k_H (yw - w(v t)),
-- w(x) = N(x) u. The run starts from the static equilibrium with the wheel
-- over the left support and ends as it reaches the right one.
local fe = require "ttb.fe_track"
local L = 16
local N = arg("ELEMENTS", 6, "elements of the span")
local p = params {
  EI  = { 4e9,   "N m^2",  "beam bending stiffness" },
  mu  = { 4000,  "kg/m",   "beam mass per length" },
  v   = { 25,    "m/s",    "speed" },
  m_b = { 4000,  "kg",     "body mass", fit = true },
  m_w = { 600,   "kg",     "wheel mass" },
  k_s = { 4e5,   "N/m",    "suspension stiffness", fit = true },
  c_s = { 1.5e4, "N s/m",  "suspension damping", fit = true },
  k_H = { 2e8,   "N/m",    "contact stiffness" },
  g   = { 9.81,  "m/s^2",  "gravity" },
}
local yb = coord("yb", "m", "body displacement (up)")
local yw = coord("yw", "m", "wheel displacement (up)")
local b = fe.beam { name = "deck", from = 0, to = L, elements = N, EI = p.EI, mu = p.mu,
                    damping = { f1 = 2, f2 = 40, zeta = 0.02 }, g = p.g }
local wc = b:w(p.v * t)
kinetic(p.m_b * dot(yb) ^ 2 / 2 + p.m_w * dot(yw) ^ 2 / 2)
spring(p.k_s, p.c_s, yb - yw)
spring(p.k_H, 0, yw - wc)
gravity(p.g, { { p.m_b, yb }, { p.m_w, yw } })
output("body_acc", ddot(yb), "m/s^2")
output("contact", p.k_H * (wc - yw), "N")
output("mid", b:w(L / 2), "m")
output("mid_acc", ddot(b:w(L / 2)), "m/s^2")
duration(L / p.v)
