local p = params { k = { -5, "N/m" } }
local s = substructure { name = "t", kind = "track", x_a = 0, x_b = 6, l_s = 0.6,
                         props = { EI = 1e6, mu = 60, k_p = p.k, m_s = 100, k_b = 1e8, m_b = 300, k_f = 1e7 } }
