-- A potential energy that depends on a velocity.
local p = params { m = { 1, "kg", "mass" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
potential(x * dot(x))
