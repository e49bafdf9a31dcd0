model "two_mass_chain"
fit { "c1", start = 1, uper = 3 }
data { "short.csv", output = "y1" }
