-- A user's variant, not shipped: a two-mode beam under a moving spring-mass
-- (a one-axle vehicle), to run end to end through `ttb run FILE.lua`:
-- generated, compiled, verified, cached and loaded at run time.
local beam = require "ttb.beam"
local p = params {
  L  = { 20,     "m",     "span" },
  EI = { 2e9,    "N m^2", "bending stiffness" },
  mu = { 800,    "kg/m",  "mass per length" },
  m  = { 1000,   "kg",    "sprung mass" },
  k  = { 1e5,    "N/m",   "suspension stiffness" },
  c  = { 2e3,    "N s/m", "suspension damping" },
  v  = { 15,     "m/s",   "speed" },
  g  = { 9.81,   "m/s^2", "gravity" },
}
local y = coord("y", "m")
local b = beam.simply_supported { name = "beam", L = p.L, EI = p.EI, mu = p.mu, modes = 2 }
local w = b:w(p.v * t)
kinetic(p.m * dot(y) ^ 2 / 2)
spring(p.k, p.c, y - w)
gravity(p.g, { { p.m, y } })
include(b)
duration(p.L / p.v)
output("body", y, "m", { relative = true })
output("midspan", b:w(p.L / 2), "m")
