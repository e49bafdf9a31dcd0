-- One rail line of ballasted track on the embankment, 24 m long, under a
-- constant force P moving at v: the same continuum as the modal approach
-- track (ttb.approach_track on the subgrade, MODES sine modes of the line per
-- layer) or as the finite-element track (ttb.fe_track, FE > 0: sleeper
-- spacing 0.6 / FE m, two Hermite rail elements a bay), for
-- test_convergence.
--
-- Every track property is given per metre of line, and a rail seat (one
-- sleeper bay, l_s) gets the per-metre value times l_s, so that as l_s -> 0
-- the finite-element track's discrete sleepers, pads and ballast masses tend
-- to the modal track's smeared layers:
--   rail EI_r, mu_r (Euler-Bernoulli) on pads k_p, c_p; sleepers rho_s;
--   ballast springs k_b, c_b; ballast rho_b; subgrade k_g, c_g to the ground
-- (the paper's per-rail-seat values divided by its 0.6 m spacing; no ballast
-- shear springs, which the modal track has not). The rail is pinned at both
-- ends of the line (the sine modes' ends; fe's ends = "pinned"). The force
-- starts at x_0 in static equilibrium and the run ends at x_1.
local approach = require "ttb.approach_track"
local fe = require "ttb.fe_track"

local FE = arg("FE", 0, "0: the modal track; n > 0: the finite-element track at sleeper spacing 0.6/n m")
local MODES = arg("MODES", 16, "sine modes of each layer of the modal track")
if math.type(FE) ~= "integer" or FE < 0 or FE > 16 then fail("argument FE: 0 to 16") end
if math.type(MODES) ~= "integer" or MODES < 1 or MODES > 128 then fail("argument MODES: 1 to 128") end

local L_T = 24 -- the line [0, L_T], m

local p = params {
  EI_r  = { 6.624e6, "N m^2",   "rail bending stiffness" },
  mu_r  = { 60.64,   "kg/m",    "rail mass per length" },
  k_p   = { 1.083e8, "N/m^2",   "rail pad stiffness per metre" },
  c_p   = { 1.25e5,  "N s/m^2", "rail pad damping per metre" },
  rho_s = { 209.2,   "kg/m",    "sleeper mass per metre" },
  k_b   = { 2.296e8, "N/m^2",   "ballast stiffness per metre" },
  c_b   = { 9.8e4,   "N s/m^2", "ballast damping per metre" },
  rho_b = { 885.7,   "kg/m",    "ballast mass per metre" },
  k_g   = { 1.292e8, "N/m^2",   "subgrade stiffness per metre" },
  c_g   = { 5.19e4,  "N s/m^2", "subgrade damping per metre" },
  P     = { 1e5,     "N",       "the moving force (downward)" },
  v     = { 30,      "m/s",     "its speed" },
  x_0   = { 6,       "m",       "its position at t = 0" },
  x_1   = { 18,      "m",       "its position at the end" },
}
local l_s = FE == 0 and 0.6 or 0.6 / FE
local rail
if FE == 0 then
  local line = approach.layered {
    name = "T", x_a = 0, x_b = L_T, modes = MODES, l_s = l_s,
    rail = { EI = p.EI_r, mu = p.mu_r }, sleeper = { m = p.rho_s * l_s },
    ballast = { m = p.rho_b * l_s },
    rail_sleeper = { k = p.k_p * l_s, c = p.c_p * l_s },
    sleeper_ballast = { k = p.k_b * l_s, c = p.c_b * l_s },
    supports = { { from = 0, to = L_T, k = p.k_g * l_s, c = p.c_g * l_s } },
  }
  rail = function(x) return line:rail_w(x) end
else
  local track = fe.track {
    name = "track", from = 0, to = L_T, l_s = l_s, ends = "pinned",
    rail = { EI = p.EI_r, mu = p.mu_r }, pad = { k = p.k_p * l_s, c = p.c_p * l_s },
    sleeper = { m = p.rho_s * l_s }, ballast = { m = p.rho_b * l_s, k = p.k_b * l_s, c = p.c_b * l_s },
    subgrade = { k = p.k_g * l_s, c = p.c_g * l_s },
  }
  rail = function(x) return track:w(x) end
end
local x = p.x_0 + p.v * t
load(-p.P, rail(x))
output("rail_mid", rail(L_T / 2), "m")
output("rail_under", rail(x), "m")
duration((p.x_1 - p.x_0) / p.v)
