-- Coordinate y has stiffness but no mass: the mass matrix is singular.
local p = params { m = { 1, "kg", "mass" }, k = { 10, "N/m", "stiffness" } }
local x = coord("x", "m")
local y = coord("y", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
spring(p.k, 0, x - y)
spring(p.k, 0, y)
