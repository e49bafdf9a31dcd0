-- Recovering the suspension damping of the three-mass vehicle on the beam.
--
-- Data: the body acceleration (noise 2e-3 m/s^2) and the beam midspan
-- deflection (noise 2e-5 m) over the whole passage at v = 5 m/s, made by
-- fit_make_data.sh with c = 2000 N s/m, sampled every 5 ms. The two records
-- have different noise levels, so each carries the weight 1/sigma; the fit
-- is robust to outliers (Huber loss at 2 sigma). Expected: c within about two
-- standard errors of 2000 N s/m.
model "three_mass"
fit { "c", start = 8000, lower = 10, upper = 1e6, log = true }
data { "fit_three_mass_body_acc.csv", output = "body_acc", weight = 1 / 2e-3 }
data { "fit_three_mass_midspan.csv", output = "midspan", weight = 1 / 2e-5 }
loss { "huber", scale = 2 }
solver { rtol = 1e-8, atol = 1e-12 }
