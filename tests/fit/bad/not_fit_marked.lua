model "two_mass_chain"
fit { "k1", start = 300 }
data { "short.csv", output = "y1" }
