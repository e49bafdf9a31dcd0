model "two_mass_chain"
fit { "c1", start = 0.5, lower = 1e-3, upper = 100 }
data { "../data/good.csv", output = "y1" }
solver { method = "hht", dt = 1e-3, hht_alpha = -0.5 }
