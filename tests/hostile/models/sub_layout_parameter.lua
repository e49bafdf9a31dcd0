local p = params { L = { 10, "m" } }
local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = p.L, elements = 4,
                         props = { EI = 1, mu = 1 } }
