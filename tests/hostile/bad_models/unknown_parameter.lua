-- A parameter that was never declared.
local p = params { m = { 1, "kg", "mass" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
spring(p.kk, 0, x)
