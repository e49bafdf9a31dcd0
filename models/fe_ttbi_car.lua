-- The paper's car over a 3D track of finite elements with a simply supported
-- bridge of two beams (docs/substructures.md "The 3D track"; the car, the
-- track's values and the bridge of models/ttbi.lua, Eroglu, Koc, Esen,
-- IJMS 242 (2023) 108023, there on modal layers).
--
-- Vehicle (ttb.vehicles.car3d, 24 DOF): car body (bounce r_cy, lateral r_cz, pitch
-- theta_cz, roll theta_cx), two bogies (the same four), four wheelsets
-- (bounce, lateral, roll); secondary and primary suspensions at z = +-a,
-- +-d_p; the car and speed of the paper's model, ttb.ttbi.system's
-- ttbi.car_values() (docs/model.md), with no parameter marked for fitting (a
-- model with a substructure has none). The front wheelset at x_1 = X0 + v t.
-- Contact (ttb.contact.hertz): per wheel a linearised Hertz spring k_H =
-- 1.3e9 N/m (models/ttbi.lua) on e_s = (r_wky - s b theta_wkx) - u_s, the
-- rail top u_s = w_s(x_k, t) + zeta_s(x_k) of rail s = +1 right, -1 left,
-- at the contact points s b, b = 0.75 m; bilateral; the lateral motion
-- grounded by k_Hz per wheelset. With CONTACT = 1 the unilateral Hertz law
-- P = C_H delta^(3/2) instead (C_H = 9.1075e10 N/m^1.5, ttbi.unilateral_contact:
-- the tangent k_H at the static wheel load), the wheel free to lift; the
-- compressions delta<k>R, delta<k>L are then event outputs. zeta_R, zeta_L are inputs (the rails'
-- vertical irregularities along the track, up positive; zero when not
-- given).
--
-- Track (ttb.fe_track's fe.track3d, substructure kind "track2"): two UIC60
-- rails at +-b_r, b_r = b = 0.75 m (under the contact points), each in
-- Hermite Euler-Bernoulli elements of l_s / RAIL (E_r I_r = 2.059e11 x
-- 3.217e-5 N m^2, mu_r = 60.64 kg/m, undamped as the paper's c_r = 0), on
-- rail pads (k_p, c_p per rail seat) every l_s = 0.6 m to sleepers rigid in
-- roll: w_s and phi_s, the sleeper's w at the lateral offset y being
-- w_s + y phi_s; pad s joins rail s to w_s + s b_r phi_s. The sleeper's mass
-- m_s is two of the paper's rail seats (2 x 125.5 kg); its roll inertia
-- I_s = m_s l_sl^2 / 12 of a uniform bar l_sl = 2.6 m long (a concrete
-- sleeper's length: this file's choice, the paper has no roll). Under each
-- sleeper end s, from w_s + s b_b phi_s (b_b = b_r), the ballast spring
-- (k_b, c_b) to a ballast mass m_ba on the ground spring (k_f, c_f): the
-- paper's per-rail-seat values (Zhai, Wang & Lin 2004), its ballast-bridge
-- spring k_f both on the subgrade off the bridge and on the bridge (layout
-- "bed", k_d = k_f). No ballast shear springs (k_w = c_w = 0), as the
-- paper's layered track: Zhai's k_w = 7.84e7 N/m (models/fe_coach.lua,
-- `--set k_w=7.84e7`) ties the ballast masses over the deck into a chain
-- that acts as a string (tension about k_w l_s) beside the beam and carries
-- part of the load to the supports: the static midspan deflection under the
-- car's four axles (78.48 kN a wheel) is then 14.03 mm instead of 18.29 mm,
-- which is the beam's own P a (3 L^2 - 4 a^2) / (48 E_b I_b) summed over
-- the axles (18.33 mm). The track
-- weighs nothing (g = 0 on it): like the paper's, its coordinates are
-- measured from its own equilibrium under self-weight (it is linear).
-- Bridge: [APPROACH, APPROACH + L], L = 50 m, two beams, the right under
-- the right rail (E_b I_bR) and the left under the left (E_b I_bL), E_b =
-- 2.1e11 Pa, I_bR = 0.1774, I_bL = 0.1906 m^4, mu_b = 18000 kg/m each, each
-- its own line of Hermite elements with a node under every sleeper, pinned
-- at both ends; Rayleigh damping zeta_b = 0.02 at each beam's own first
-- frequency f_1 = pi / (2 L^2) sqrt(E_b I_b / mu_b) (the paper's xi_b for
-- the first mode) and at 30 Hz. The magnetic field of the paper (H_m = 0
-- in its reference case) is not modelled here.
-- Layout: APPROACH m of track before the bridge and AFTER m after it
-- (default 30, 30); the run starts with the rear wheelset 10 m into the
-- track (x_1 = 10 + 2 (l_b + l_w)) and ends with the front wheelset 10 m
-- before the track's end, at the paper's speed v = 7.232 m/s.
--
-- Outputs: car_acc (car body vertical acceleration), car_roll (relative to
-- the start), deck_mid_right and deck_mid_left (the beams' midspan
-- deflections, up positive), rail_w1R (the right rail under the front
-- wheelset), P<k>R, P<k>L (contact forces, compression positive).
--
--   build/bin/ttb run models/fe_ttbi_car.lua --method newmark --dt 1e-3
local fe = require "ttb.fe_track"
local ttbi = require "ttb.ttbi.system"
local car3d = require "ttb.vehicles.car3d"
local contact = require "ttb.contact"

local APPROACH = arg("APPROACH", 30, "track before the bridge [m]")
local AFTER = arg("AFTER", 30, "track after the bridge [m]")
local RAIL = arg("RAIL", 2, "rail elements per sleeper bay (0.3 m elements at 2)")
local CONTACT = arg("CONTACT", 0, "0 Hertz linearised (k_H), 1 Hertz unilateral (C_H)")
if math.type(RAIL) ~= "integer" or RAIL < 1 or RAIL > 64 then
  fail("argument RAIL: a whole number from 1 to 64")
end
if CONTACT ~= 0 and CONTACT ~= 1 then fail("argument CONTACT: 0 or 1") end
local L, l_s = 50, 0.6
local x_b = APPROACH + L + AFTER

local spec = ttbi.car_values() -- the paper's car and speed (ttb.ttbi.system)
for name, value in pairs {
  k_H   = { 1.3e9,  "N/m",    "linearised Hertz contact stiffness per wheel (CONTACT 0)" },
  C_H   = { 9.1075e10, "N/m^1.5", "Hertz contact constant per wheel (CONTACT 1)" },
  -- track (Zhai, Wang & Lin 2004; per rail seat unless said)
  E_r   = { 2.059e11, "Pa",   "rail Young's modulus" },
  I_r   = { 3.217e-5, "m^4",  "rail second moment of area" },
  mu_r  = { 60.64,  "kg/m",   "rail mass per length" },
  m_s   = { 251,    "kg",     "sleeper mass (two rail seats of 125.5 kg)" },
  l_sl  = { 2.6,    "m",      "sleeper length (for its roll inertia)" },
  m_ba  = { 531.4,  "kg",     "ballast mass per rail seat" },
  k_p   = { 6.5e7,  "N/m",    "rail pad stiffness per rail seat" },
  c_p   = { 7.5e4,  "N s/m",  "rail pad damping per rail seat" },
  k_bal = { 1.3775e8, "N/m",  "ballast stiffness per rail seat" },
  c_bal = { 5.88e4, "N s/m",  "ballast damping per rail seat" },
  k_f   = { 7.75e7, "N/m",    "ballast-bridge (subgrade) stiffness per rail seat" },
  c_f   = { 3.115e4, "N s/m", "ballast-bridge (subgrade) damping per rail seat" },
  k_w   = { 0,      "N/m",    "ballast shear stiffness (none, as the paper; Zhai: 7.84e7)" },
  c_w   = { 0,      "N s/m",  "ballast shear damping (none, as the paper; Zhai: 8e4)" },
  -- bridge
  E_b   = { 2.1e11, "Pa",     "bridge beam Young's modulus" },
  mu_bb = { 18000,  "kg/m",   "bridge beam mass per length (each beam)" },
  I_bR  = { 0.1774, "m^4",    "right bridge beam second moment of area" },
  I_bL  = { 0.1906, "m^4",    "left bridge beam second moment of area" },
  zeta_b = { 0.02,  "1",      "bridge damping ratio (first mode and 30 Hz)" },
} do
  spec[name] = value
end
local p = params(spec)

local function f1(I_b) return pi / (2 * L ^ 2) * sqrt(p.E_b * I_b / p.mu_bb) end
local track = fe.track3d {
  name = "track", from = 0, to = x_b, l_s = l_s, rail_per_bay = RAIL, g = 0, b_r = 0.75,
  rail = { EI = p.E_r * p.I_r, mu = p.mu_r },
  pad = { k = p.k_p, c = p.c_p },
  sleeper = { m = p.m_s, I = p.m_s * p.l_sl ^ 2 / 12 },
  ballast = { m = p.m_ba, k = p.k_bal, c = p.c_bal, k_w = p.k_w, c_w = p.c_w },
  subgrade = { k = p.k_f, c = p.c_f },
  bridges = { { from = APPROACH, to = APPROACH + L, layout = "bed", mu = p.mu_bb,
                k = p.k_f, c = p.c_f,
                right = { EI = p.E_b * p.I_bR, damping = { f1 = f1(p.I_bR), f2 = 30, zeta = p.zeta_b } },
                left = { EI = p.E_b * p.I_bL, damping = { f1 = f1(p.I_bL), f2 = 30, zeta = p.zeta_b } } } },
}

local zeta = {
  [1] = input("zeta_R", "m", "vertical irregularity of the right rail (up positive) along the track"),
  [-1] = input("zeta_L", "m", "vertical irregularity of the left rail (up positive) along the track"),
}
local rails = { [1] = track:rail(1), [-1] = track:rail(-1) }
local profiles = { [1] = function(x) return zeta[1](x) end, [-1] = function(x) return zeta[-1](x) end }
local c
if CONTACT == 0 then
  c = contact.hertz { rails = rails, k_H = p.k_H, k_Hz = p.k_Hz, b = p.b, zeta = profiles }
else
  c = contact.unilateral { rails = rails, C_H = p.C_H, k_Hz = p.k_Hz, b = p.b, zeta = profiles,
                           Q0 = p.g * (p.m_c + 2 * p.m_b + 4 * p.m_w) / 8 }
end
local span = 2 * (p.l_b + p.l_w)
local front = 10 + span + p.v * t
local train = car3d.new { front = front, g = p.g, contact = c, p = p }
duration((x_b - 20 - span) / p.v)

local mid = APPROACH + L / 2
output("car_acc", ddot(train.car.y), "m/s^2")
output("car_roll", train.car.roll, "rad", { relative = true })
output("deck_mid_right", track:deck(1, 1):w(mid), "m")
output("deck_mid_left", track:deck(1, -1):w(mid), "m")
output("rail_w1R", track:rail(1):w(train.x[1]), "m")
for k = 1, 4 do
  output("P" .. k .. "R", train.contact_force[k][1], "N")
  output("P" .. k .. "L", train.contact_force[k][-1], "N")
end
if CONTACT == 1 then
  for k = 1, 4 do
    output("delta" .. k .. "R", train.compression[k][1], "m", { event = true })
    output("delta" .. k .. "L", train.compression[k][-1], "m", { event = true })
  end
end
output("x1", front, "m")
report("f1_right", f1(p.I_bR), "Hz")
report("f1_left", f1(p.I_bL), "Hz")
