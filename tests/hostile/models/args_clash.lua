local p = params { m = { 1, "kg", "mass" } }
local N = arg("m", 2, "an argument named as the parameter")
local x = coord("x", "m")
kinetic(0.5 * p.m * dot(x)^2)
