-- A coach over a ballasted track of finite elements with a simply supported
-- bridge (docs/substructures.md): the field's standard case, one rail of a
-- symmetric vehicle and track in the vertical plane.
--
-- Track (ttb.fe_track, per rail seat, Zhai's ballasted track): a UIC60 rail
-- (E I = 6.625e6 N m^2, mu = 60.64 kg/m) in Hermite elements of l_s / RAIL
-- on pads (k_p, c_p) every l_s = 0.6 m, sleepers m_s, ballast masses m_b on
-- the ballast spring (k_b, c_b), tied by shear springs (k_w, c_w), on the
-- subgrade (k_f, c_f); the approach of APPROACH m, the bridge of SPAN m, the
-- track after it of AFTER m (the case: 51.6, 50.1, 63.9). Over the bridge the
-- layout LAYOUT: 0 "bed" (sleeper - ballast spring - ballast mass - deck
-- spring k_d - deck), 1 "spring" (sleeper - ballast spring - deck), 2
-- "lumped" (as 1, the ballast mass lumped on the deck). The deck (per rail):
-- E I, mu, a node under every sleeper, pinned at both ends, Rayleigh damping
-- zeta_d at its first frequency and at 30 Hz; the rail's Rayleigh damping
-- zeta_r at 50 and 500 Hz.
-- Vehicle (ttb.vehicles.car2d, the coach's halves, on ttb.contact.unilateral): car body, two bogies, four
-- wheels; secondary (k_s, c_s) and primary (k_1, c_1) suspensions; Hertz's
-- contact law P = C_H delta^(3/2) (unilateral, the wheel may lift), C_H
-- from G = 4.57e-8 R^-0.149 m/N^(2/3) for the wheel radius R = 0.46 m.
-- Representative values of a passenger coach (the masses and inertias of
-- the Manchester benchmark coach, halved); they are this file's choice.
-- The track's and the bridge's own weight is left out (no g on the
-- substructure): their dead-load deflection is built out by the camber, so
-- the wheels find the rail straight where no train is; the vehicle's weight
-- is there (its static equilibrium on the track is the start).
-- The rail's irregularity is the input zeta (m, upward positive: the
-- rail top is lower where zeta < 0), e.g. an FRA class 6 profile from
-- `ttb irregularity`.
-- The run starts with the rear wheel 10 m into the track and ends with the
-- front wheel 10 m before its end, at speed v.
local fe = require "ttb.fe_track"
local car2d = require "ttb.vehicles.car2d"
local contact = require "ttb.contact"

local APPROACH = arg("APPROACH", 51.6, "track before the bridge [m]")
local SPAN = arg("SPAN", 50.1, "the bridge's span [m]")
local AFTER = arg("AFTER", 63.9, "track after the bridge [m]")
local RAIL = arg("RAIL", 2, "rail elements per sleeper bay (0.3 m elements at 2)")
local LAYOUT = arg("LAYOUT", 0, "over the bridge: 0 bed, 1 spring, 2 lumped ballast")
for _, a in ipairs { { "RAIL", RAIL }, { "LAYOUT", LAYOUT } } do
  if math.type(a[2]) ~= "integer" or a[2] < 0 or a[2] > 64 then
    fail("argument " .. a[1] .. ": a whole number from 0 to 64")
  end
end
if RAIL < 1 or LAYOUT > 2 then fail("RAIL >= 1 and LAYOUT 0, 1 or 2") end
local l_s = 0.6
local x_b = APPROACH + SPAN + AFTER

local p = params {
  v = { 120 / 3.6, "m/s", "speed (120 km/h)" },
  g = { 9.81, "m/s^2", "gravity" },
  -- vehicle, per rail
  m_c = { 16000, "kg", "car body (half)" }, I_c = { 0.985e6, "kg m^2", "car body pitch (half)" },
  m_b = { 1307.5, "kg", "bogie (half)" }, I_b = { 738, "kg m^2", "bogie pitch (half)" },
  m_w = { 906.5, "kg", "wheel (half a wheelset)" },
  l_b = { 9.5, "m", "half the bogie spacing" }, l_w = { 1.28, "m", "half the wheelbase" },
  k_s = { 4.3e5, "N/m", "secondary stiffness per bogie" },
  c_s = { 2.0e4, "N s/m", "secondary damping per bogie" },
  k_1 = { 1.22e6, "N/m", "primary stiffness per wheel" },
  c_1 = { 4.0e3, "N s/m", "primary damping per wheel" },
  C_H = { 8.6e10, "N/m^1.5", "Hertz constant of a wheel on the rail" },
  -- track, per rail seat
  EI_r = { 6.625e6, "N m^2", "rail bending stiffness (UIC60)" },
  mu_r = { 60.64, "kg/m", "rail mass per length" },
  zeta_r = { 0.01, "", "rail damping ratio at 50 and 500 Hz" },
  k_p = { 7.8e7, "N/m", "rail pad stiffness" }, c_p = { 5.0e4, "N s/m", "rail pad damping" },
  m_s = { 125.5, "kg", "sleeper (half)" },
  k_bal = { 1.8e8, "N/m", "ballast stiffness" }, c_bal = { 5.88e4, "N s/m", "ballast damping" },
  m_bal = { 682.6, "kg", "ballast mass under a sleeper end" },
  k_w = { 7.84e7, "N/m", "ballast shear stiffness" }, c_w = { 8.0e4, "N s/m", "ballast shear damping" },
  k_f = { 6.5e7, "N/m", "subgrade stiffness" }, c_f = { 3.1e4, "N s/m", "subgrade damping" },
  -- bridge, per rail
  EI_d = { 1.35e11, "N m^2", "deck bending stiffness (half)" },
  mu_d = { 1.0e4, "kg/m", "deck mass per length (half)" },
  zeta_d = { 0.02, "", "deck damping ratio" },
  k_d = { 1.0e9, "N/m", "ballast to deck stiffness (bed layout)" },
  c_d = { 6.0e4, "N s/m", "ballast to deck damping (bed layout)" },
}

local f1 = pi / (2 * SPAN ^ 2) * sqrt(p.EI_d / p.mu_d)
local track = fe.track {
  name = "track", from = 0, to = x_b, l_s = l_s, rail_per_bay = RAIL,
  rail = { EI = p.EI_r, mu = p.mu_r, damping = { f1 = 50, f2 = 500, zeta = p.zeta_r } },
  pad = { k = p.k_p, c = p.c_p }, sleeper = { m = p.m_s },
  ballast = { m = p.m_bal, k = p.k_bal, c = p.c_bal, k_w = p.k_w, c_w = p.c_w },
  subgrade = { k = p.k_f, c = p.c_f },
  bridges = { { from = APPROACH, to = APPROACH + SPAN,
                layout = ({ "bed", "spring", "lumped" })[LAYOUT + 1],
                EI = p.EI_d, mu = p.mu_d, damping = { f1 = f1, f2 = 30, zeta = p.zeta_d },
                k = p.k_d, c = p.c_d } },
}
local zeta = input("zeta", "m", "the rail's vertical irregularity")
local span = 2 * (p.l_b + p.l_w)
local coach = car2d.new {
  front = 10 + span + p.v * t, g = p.g,
  contact = contact.unilateral { rail = track, zeta = function(x) return zeta(x) end, C_H = p.C_H,
                                 Q0 = (p.m_c / 4 + p.m_b / 2 + p.m_w) * p.g },
  p = { m_c = p.m_c, I_c = p.I_c, m_b = p.m_b, I_b = p.I_b, m_w = p.m_w, l_b = p.l_b, l_w = p.l_w,
        k_s = p.k_s, c_s = p.c_s, k_p = p.k_1, c_p = p.c_1 },
}
duration((x_b - 20 - span) / p.v)

local mid = APPROACH + SPAN / 2
output("deck_mid", track:deck(1):w(mid), "m")
output("deck_mid_acc", ddot(track:deck(1):w(mid)), "m/s^2")
output("rail_mid", track:w(mid), "m")
output("body_acc", ddot(coach.car.y), "m/s^2")
for k = 1, 4 do
  output("P" .. k, coach.contact_force[k][0], "N")
  output("rail_w" .. k, track:w(coach.x[k]), "m")
end
output("contact1", coach.compression[1][0], "m", { event = true })
report("f1_deck", f1, "Hz")
