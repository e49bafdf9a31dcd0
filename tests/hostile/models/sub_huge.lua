-- A track of 2 km in 1 mm elements: over the substructure's DOF bound.
local s = substructure { name = "t", kind = "track", x_a = 0, x_b = 2000, l_s = 0.6,
                         rail_per_bay = 600, props = { EI = 1, mu = 1, k_p = 1, m_s = 1, k_b = 1 } }
