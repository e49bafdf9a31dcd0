local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 0 / 0, elements = 4,
                         props = { EI = 1, mu = 1 } }
