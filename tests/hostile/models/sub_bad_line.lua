local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 10, elements = 4,
                         props = { EI = 1e6, mu = 100 } }
output("w", field(s, 3, 0, 5), "m")
