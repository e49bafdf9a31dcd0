-- A beam read at 3000 moving points: over the generator's bound on the
-- points of substructures (their forces' Jacobian grows with the square).
local s = substructure { name = "b", kind = "beam", x_a = 0, x_b = 30, elements = 10,
                         props = { EI = 1, mu = 1 } }
for i = 1, 3000 do load(-1, field(s, 0, 0, t + i * 0.001)) end
