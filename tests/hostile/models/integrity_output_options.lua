local p = params { m = { 1, "kg", "mass" }, k = { 100, "N/m", "stiffness" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
potential(p.k * x^2 / 2)
duration(2)
output("x", x, "m", true)
