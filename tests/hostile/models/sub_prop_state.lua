local y = coord("y", "m")
kinetic(dot(y) ^ 2 / 2)
local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 10, elements = 4,
                         props = { EI = 1 + y, mu = 1 } }
