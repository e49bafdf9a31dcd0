local p = params { EI = { 1e6, "N m^2" }, v = { 10, "m/s", fit = true } }
local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 10, elements = 4,
                         props = { EI = p.EI, mu = 100 } }
load(-1000, field(s, 0, 0, p.v * t))
output("w", field(s, 0, 0, 5), "m")
