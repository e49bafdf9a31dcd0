-- A kinetic energy of degree three in the velocities.
local p = params { m = { 1, "kg", "mass" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 3)
