model "two_mass_chain"
fit { "c1", start = 1 }
features { "features_speed.csv" }
