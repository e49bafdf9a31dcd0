local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 10, elements = 4,
                         element = 8, props = { EI = 1, mu = 1 } }
