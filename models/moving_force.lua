-- A constant force crossing a simply supported beam (Fryba, "Vibration of
-- solids and structures under moving loads", ch. 1).
--
-- Coordinates: beam modal coordinates q_1..q_n (here one mode, the classic
-- one-term solution). The force P acts downward at x = v t while 0 <= x <= L:
--   T = 1/2 mu sum qi'^2,  V = 1/2 EI sum (i pi/L)^4 qi^2,  Q_i = -P phi_i(v t).
-- Closed form (undamped, one mode, from rest): with alpha = v / (2 f_1 L),
--   w(L/2, t) / w_1 = [sin(pi v t / L) - alpha sin(omega_1 t)] / (1 - alpha^2),
--   w_1 = 2 P L^3 / (pi^4 EI) the one-mode static deflection. Against the exact
--   static deflection w_st = P L^3 / (48 EI), the peak DAF is 1.743 at alpha = 0.618.
local beam = require "ttb.beam"

local p = params {
  L  = { 30,       "m",    "span" },
  EI = { 4.8125e9, "N m^2", "bending stiffness" },
  mu = { 1000,     "kg/m", "mass per length" },
  c  = { 0,        "N s/m^2", "viscous damping per length" },
  P  = { 1e5,      "N",    "force (downward)" },
  v  = { 20,       "m/s",  "speed" },
}

local b = beam.simply_supported { name = "beam", L = p.L, EI = p.EI, mu = p.mu, c = p.c, modes = 1 }
include(b)
load(-p.P, b:w(p.v * t))

duration(p.L / p.v)

output("midspan", b:w(p.L / 2), "m")
output("midspan_acc", ddot(b:w(p.L / 2)), "m/s^2")
output("daf", b:w(p.L / 2) / (-p.P * p.L ^ 3 / (48 * p.EI)), "-")
