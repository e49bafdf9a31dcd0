model "two_mass_chain"
fit { "c1", start = 1 }
data { "short.csv", output = "y3" }
