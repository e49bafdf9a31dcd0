-- Two uncoupled forced oscillators a and b, both dampers marked for fitting:
-- a record of a alone says nothing about c_b (the identifiability test).
--   T = 1/2 m ya'^2 + 1/2 m yb'^2,  V = 1/2 k ya^2 + 1/2 k yb^2,
--   D = 1/2 c_a ya'^2 + 1/2 c_b yb'^2,  Q = F0 cos(W t) on each.
local p = params {
  m   = { 1.0, "kg",    "mass" },
  k   = { 100, "N/m",   "spring" },
  c_a = { 0.5, "N s/m", "damper of a", fit = true },
  c_b = { 0.3, "N s/m", "damper of b", fit = true },
  F0  = { 1.0, "N",     "force amplitude" },
  W   = { 7,   "rad/s", "force circular frequency" },
}
local ya, yb = coord("ya", "m"), coord("yb", "m")
kinetic(p.m * dot(ya) ^ 2 / 2 + p.m * dot(yb) ^ 2 / 2)
spring(p.k, p.c_a, ya)
spring(p.k, p.c_b, yb)
force(ya, p.F0 * cos(p.W * t))
force(yb, p.F0 * cos(p.W * t))
duration(5)
output("ya", ya, "m")
output("yb", yb, "m")
