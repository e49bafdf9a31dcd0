-- A simply supported span of finite elements crossed by the EN 1991-2 HSLM-A
-- trains as moving axle loads: the model of `ttb check --deck fe`
-- (docs/check.md), one file for every bridge through its structural
-- arguments SPAN (the span L [m]) and ELEMENTS (Hermite elements over it,
-- a multiple of 4 so that midspan and the quarter points are nodes):
--   ttb sweep models/hslm_fe_bridge.lua --arg SPAN=20 --arg ELEMENTS=16 \
--       --vary v=40:120:0.5 --vary train=1:10:1
--
-- The deck (ttb.fe_track's fe.beam, docs/substructures.md): Euler-Bernoulli
-- elements of length l = L / ELEMENTS, lumped mass, pinned at both ends,
--   M u'' + C u' + K u = sum_k N(v t - x_k) (-P_k),   C = a M + b K,
-- Rayleigh damping whose a [1/s] and b [s] the check sets from two
-- frequencies and the standard's ratio zeta:
--   a = 2 zeta w1 w2 / (w1 + w2),  b = 2 zeta / (w1 + w2),
-- so that zeta(w) = a / (2 w) + b w / 2 equals zeta at w1 and w2 and is
-- below it between them. Train: parameter train = j selects HSLM-A<j>
-- (ttb.en1991.hslm_axles: axle slot k at x_k behind the first axle, force P_k); an
-- axle off the span puts no force on it. No weight of the deck: the
-- deflections are the train's, as in models/hslm_bridge.lua.
-- The run starts at rest with the first axle at the left support and ends half
-- a first-mode period after the last axle has left the span:
--   t_end = (length + L) / v + pi / omega_1,  omega_1 = (pi / L)^2 sqrt(EI / mu).
-- Outputs: deflection and acceleration at midspan and the quarter points
-- (downward deflection is negative), named as models/hslm_bridge.lua's.
local fe = require "ttb.fe_track"
local hslm_axles = require "ttb.en1991.hslm_axles"

local L = arg("SPAN", 20, "span [m]")
local N = arg("ELEMENTS", 16, "elements of the span (a multiple of 4)")
if not (L >= 2 and L <= 1000) then fail("argument SPAN: a span of 2 to 1000 m") end
if math.type(N) ~= "integer" or N < 4 or N % 4 ~= 0 then
  fail("argument ELEMENTS: a multiple of 4 (midspan and the quarter points are nodes)")
end

local p = params {
  EI    = { 1.4e10,  "N m^2", "bending stiffness" },
  mu    = { 15000,   "kg/m",  "mass per length" },
  a     = { 0.3,     "1/s",   "Rayleigh damping, mass-proportional" },
  b     = { 1e-4,    "s",     "Rayleigh damping, stiffness-proportional" },
  v     = { 60,      "m/s",   "speed" },
  train = { 1,       "1",     "HSLM-A train (1 to 10)" },
}

local deck = fe.beam { name = "deck", from = 0, to = L, elements = N, EI = p.EI, mu = p.mu,
                       damping = { a = p.a, b = p.b } }
for _, axle in ipairs(hslm_axles.axles(p.train)) do load(-axle.P, deck:w(p.v * t - axle.x)) end

local omega1 = (pi / L) ^ 2 * sqrt(p.EI / p.mu)
duration((hslm_axles.length(p.train) + L) / p.v + pi / omega1)
report("n0", omega1 / (2 * pi), "Hz")
for _, point in ipairs { { "q1", 1 / 4 }, { "mid", 1 / 2 }, { "q3", 3 / 4 } } do
  local w = deck:w(point[2] * L)
  output("disp_" .. point[1], w, "m")
  output("acc_" .. point[1], ddot(w), "m/s^2")
end
