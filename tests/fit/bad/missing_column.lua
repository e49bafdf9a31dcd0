model "two_mass_chain"
fit { "c1", start = 1 }
data { "missing_column.csv", output = "y1", weights = "w" }
