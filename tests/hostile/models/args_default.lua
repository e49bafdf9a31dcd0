local N = arg("N", "2", "a default that is a string")
local x = coord("x", "m")
kinetic(0.5 * dot(x)^2)
