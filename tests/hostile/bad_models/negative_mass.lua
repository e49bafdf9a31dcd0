-- A negative mass default.
local p = params { m = { -2, "kg", "mass" }, k = { 10, "N/m", "stiffness" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
spring(p.k, 0, x)
