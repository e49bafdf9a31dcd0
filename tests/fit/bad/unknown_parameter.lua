model "two_mass_chain"
fit { "c3", start = 1 }
data { "short.csv", output = "y1" }
