model "two_mass_chain"
fit { "c1", start = 0.5, lower = 1e-3, upper = 100 }
data { "../data/integrity_no_unit.csv", output = "y1" }
