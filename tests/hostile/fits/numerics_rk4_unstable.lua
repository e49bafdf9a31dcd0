-- rk4 at twice its stability limit for the chain (2 sqrt(2) / omega_max = 0.1 s)
model "two_mass_chain"
fit { "c1", start = 0.5, lower = 1e-3, upper = 100 }
data { "../data/crlf.csv", output = "y1" }
solver { method = "rk4", dt = 0.2 }
