-- A mass that moves with the beam (rigid contact): refused.
local p = params { v = { 10, "m/s" } }
local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 10, elements = 4,
                         props = { EI = 1e6, mu = 100 } }
kinetic(50 * dot(field(s, 0, 0, p.v * t)) ^ 2)
