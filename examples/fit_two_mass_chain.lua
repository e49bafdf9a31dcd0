-- Recovering the two dampers of the two-mass chain from noisy records.
--
-- Data: y1(t) forced at W = 15 rad/s and y2(t) forced at W = 12 rad/s, both
-- made by fit_make_data.sh with c1 = 0.5, c2 = 0.2 N s/m plus Gaussian noise
-- of 0.2 mm (seeds 1 and 2), sampled every 0.01 s over 10 s. The two records
-- come from different overrides, so they are two runs fitted jointly (in
-- parallel). Both dampers are fitted in log space, which keeps them positive.
-- Expected: c1, c2 within about 2 standard errors of 0.5 and 0.2.
model "two_mass_chain"
fit { "c1", start = 1.5, lower = 1e-3, upper = 100, log = true }
fit { "c2", start = 0.05, lower = 1e-3, upper = 100, log = true }
data { "fit_two_mass_chain_y1.csv", output = "y1" }
data { "fit_two_mass_chain_y2_W12.csv", output = "y2", set = { W = 12 } }
solver { rtol = 1e-8, atol = 1e-12 }
