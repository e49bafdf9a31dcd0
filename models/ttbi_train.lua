-- The paper's track and bridge (docs/model.md; Eroglu, Koc, Esen, IJMS 242
-- (2023) 108023) under a train of CARS coupled cars, Hertz contact, rails with the
-- irregularity inputs zeta_R and zeta_L of ttbi.lua, zero unless given
-- (docs/model.md "Train of several cars").
--
-- Arguments (ttb run ttbi_train --arg CARS=8 --arg MODES=16; ttb info lists them):
local CARS = arg("CARS", 3, "cars in the train, each the paper's car (24 coordinates)")
local MODES = arg("MODES", 4, "sine modes per track layer and side (the paper's 4)")
if math.type(CARS) ~= "integer" or CARS < 1 or CARS > 64 then
  fail("argument CARS: a whole number of cars from 1 to 64")
end
if math.type(MODES) ~= "integer" or MODES < 1 or MODES > 256 then
  fail("argument MODES: a whole number of modes from 1 to 256")
end
--
-- Coordinates: 24 per car (ttb.vehicles.car3d, prefix c<k>_: car body, two bogies,
-- four wheelsets) and 8 MODES for the track and bridge (ttb.track, per side
-- rail, sleeper, ballast, bridge): 24 CARS + 8 MODES, 104 by default.
-- Energies: those of ttbi.lua for every car (suspensions, gravity, Hertz
-- springs V = 1/2 k_H [(r_wky - s b theta_wkx) - w_r,s(x_k, t)]^2) and of
-- the track, bridge and field, plus a coupler between consecutive car bodies
-- (ttb.train), vertical and lateral spring-dampers at the coupler points,
--   e_v = (r_cy + x_r theta_cz)_k - (r_cy + x_f theta_cz)_(k+1),  x_f = l_b + l_w + o,
--   e_l = (r_cz + h_cp theta_cx)_k - (r_cz + h_cp theta_cx)_(k+1),  x_r = x_f - l_car.
-- The cars follow one another coupler to coupler: car k's first axle is at
--   x_k = v t - (k - 1) l_car,
-- the train's first axle entering the span at t = 0. The run ends when the
-- last axle is L past the bridge: t_end = (2 L + s_last + 2 l_b + 2 l_w) / v.
-- The car length, overhang and coupler values are assumed (the paper has one
-- car): l_car = 26 m over the couplers, o = 3 m ahead of the first axle, and
-- a coupler of 1 MN/m and 10 kN s/m vertically and laterally, 0.6 m below
-- the car body's centre; k_cv = k_cl = 0 uncouples the cars.
-- Outputs: per car k, car<k>_disp and car<k>_acc (car body vertical, the
-- displacement relative to t = 0); bridge midspan deflections and
-- accelerations per beam; x1_over_L = v t / L. Reports: the bare bridge
-- frequencies and critical speeds of ttbi (d = 2 l_b + 2 l_w).
local ttbi = require "ttb.ttbi.system"
local contact = require "ttb.contact"
local train = require "ttb.train"

local p = ttbi.parameters()
local pt = params {
  k_H   = { 1.3e9, "N/m",   "linearised Hertz contact stiffness per wheel" },
  l_car = { 26,    "m",     "car length over the couplers" },
  o_car = { 3,     "m",     "front coupler to the car's first axle" },
  k_cv  = { 1.0e6, "N/m",   "coupler vertical stiffness" },
  c_cv  = { 1.0e4, "N s/m", "coupler vertical damping" },
  k_cl  = { 1.0e6, "N/m",   "coupler lateral stiffness" },
  c_cl  = { 1.0e4, "N s/m", "coupler lateral damping" },
  h_cp  = { -0.6,  "m",     "coupler height above the car body's centre" },
}

local sides = ttbi.sides(p, MODES)
local wheel_rail = contact.hertz { rails = { [1] = sides[1].rail, [-1] = sides[-1].rail },
                                   k_H = pt.k_H, k_Hz = p.k_Hz, b = p.b, zeta = ttbi.irregularity() }
local car_type = { p = p, length = pt.l_car, overhang = pt.o_car }
local cars = {}
for k = 1, CARS do cars[k] = { type = car_type } end
local tr = train.new {
  cars = cars, front = p.v * t, g = p.g, contact = wheel_rail,
  coupler = { k_v = pt.k_cv, c_v = pt.c_cv, k_l = pt.k_cl, c_l = pt.c_cl, h = pt.h_cp },
}

duration((2 * p.L + tr.length) / p.v)
for k, car in ipairs(tr.cars) do
  output("car" .. k .. "_disp", car.car.y, "m", { relative = true })
  output("car" .. k .. "_acc", ddot(car.car.y), "m/s^2")
end
for _, s in ipairs { 1, -1 } do
  local w, name = sides[s]:midspan(), s == 1 and "right" or "left"
  output("midspan_" .. name, w, "m")
  output("midspan_acc_" .. name, ddot(w), "m/s^2")
end
output("x1_over_L", p.v * t / p.L, "1")
ttbi.bridge_reports(p, sides, 2 * p.l_b + 2 * p.l_w)
