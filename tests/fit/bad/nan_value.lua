model "two_mass_chain"
fit { "c1", start = 1 }
data { "nan.csv", output = "y1" }
