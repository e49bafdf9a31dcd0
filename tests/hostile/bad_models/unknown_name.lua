-- A misspelt function name.
local p = params { m = { 1, "kg", "mass" }, k = { 10, "N/m", "stiffness" } }
local x = coord("x", "m")
kinetic(p.m * dot(x) ^ 2 / 2)
potential(p.k * sinn(x) ^ 2 / 2)
