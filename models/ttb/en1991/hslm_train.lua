-- An HSLM-A train (ttb.en1991.hslm) as coupled vehicles in the vertical plane
-- (docs/hslm.md "Coupled trains"), built with ttb.train from its cars:
-- a power car, an end coach, N intermediate coaches, an end coach, a power car.
--
-- Cars: ttb.vehicles.articulated2d (car bodies and bogies in bounce and
-- pitch on their suspensions), the wheelsets in rigid contact with the deck
-- (ttb.contact.rigid on the caller's rail: they follow it, u_k = w(x_k(t)),
-- zero off the span, and bring the moving mass into its equations).
-- Articulation (Figure E.1): the N + 1 bogies between the end coaches and the
-- intermediate coaches each carry the ends of two car bodies; a car builds its
-- own bogies (the power car both, the front end coach its own and the
-- articulated bogie behind it, an intermediate coach the bogie behind it, the
-- rear end coach its own) and rests its front on the rear bogie of the car ahead.
-- Statics: the model has no gravity. Each axle's static force P is the moving
-- force of the caller (ttb.axle_loads) and every coordinate is measured from
-- the static equilibrium on the unloaded deck, which for linear springs is the
-- same motion as the vehicles' weight through preloaded springs. The masses
-- carry P/g exactly: wheelsets and bogies have the literature values below and
-- the car bodies the rest,
--   power car           m_c = 4 P/g - 4 m_w - 2 m_b                  (centred)
--   intermediate coach  m_c = M = 2 P/g - 2 m_w - m_b                 (centred)
--   end coach           m_c = 3/2 M, x_c a third of its bogie spacing from its
--                       own bogie (it puts M g on its own bogie and M g / 2 on
--                       the articulated one, which an intermediate coach loads
--                       with the other M g / 2).
-- r_c = 0.32 x the car body's bogie spacing (the literature's power car and
-- coach, docs/hslm.md). Every mass, inertia, stiffness and damping is
-- multiplied by scale (the vehicles' frequencies and damping ratios stay, their
-- dynamic forces go as scale; scale -> 0 is the moving-force train).
local articulated2d = require "ttb.vehicles.articulated2d"
local contact = require "ttb.contact"
local train = require "ttb.train"
local hslm = require "ttb.en1991.hslm"

local hslm_train = {}

hslm_train.g = 9.81 -- m/s^2: P/g of the masses

-- 2D vehicle values (one wheelset, bogie or suspension per axle or bogie
-- centre, both sides together): Domenech Monforte (2014, thesis, UPV), the
-- Eurostar power car and coaches EC2-EC8, as tabulated in TTB-2D; c_s of the
-- coaches from its end coach EC1 (docs/hslm.md).
hslm_train.power_car = { m_w = 1700, m_b = 2200, I_b = 1900, k_p = 2.6e6, c_p = 12e3,
                         k_s = 3.26e6, c_s = 90e3 }
hslm_train.coach = { m_w = 1900, m_b = 2900, I_b = 2508, k_p = 2.0e6, c_p = 12e3,
                     k_s = 580e3, c_s = 20e3 }
hslm_train.gyration = 0.32 -- r_c / bogie spacing of the car body

-- opts: train (a row of hslm.trains), front (x of the first axle, v t),
-- rail (the deck under the axles: an object with :w(x), x an axle's
-- position x(t)), scale (parameter expression). Returns the ttb.train
-- (cars[k].car the car bodies, axles the wheelset positions front to back).
function hslm_train.new(opts)
  local tr, e = opts.train, opts.scale
  local x = hslm.positions(tr)
  local P_g, pc, co = tr.P / hslm_train.g, hslm_train.power_car, hslm_train.coach
  local M = 2 * P_g - 2 * co.m_w - co.m_b
  local cars = {}
  -- a car whose first axle is axle k of the train, with its supports given by
  -- axle numbers (a bogie it builds) or an offset (the bogie ahead's centre)
  local function car(kind, k, m_c, x_c, spacing, supports)
    local s = x[k]
    local sup = {}
    for j, b in ipairs(supports) do
      sup[j] = b.at and { at = b.at } or { axles = { x[b[1]] - s, x[b[2]] - s } }
    end
    cars[#cars + 1] = { at = s, type = { p = { kind = kind, m_c = m_c, x_c = x_c, supports = sup,
                                               r = hslm_train.gyration * spacing, scale = e },
                                         build = articulated2d.new } }
  end
  local n = #x
  local function power_car(k)
    local a1, a2 = (x[k] + x[k + 1]) / 2 - x[k], (x[k + 2] + x[k + 3]) / 2 - x[k]
    car(pc, k, 4 * P_g - 4 * pc.m_w - 2 * pc.m_b, (a1 + a2) / 2, a2 - a1, { { k, k + 1 }, { k + 2, k + 3 } })
  end
  local function bogie_centre(k, from) return (x[k] + x[k + 1]) / 2 - x[from] end
  power_car(1)
  local own, art = bogie_centre(5, 5), bogie_centre(7, 5)
  car(co, 5, 1.5 * M, own + (art - own) / 3, art - own, { { 5, 6 }, { 7, 8 } })
  for j = 1, tr.N do
    local k = 5 + 2 * j
    local front, rear = bogie_centre(k, k), bogie_centre(k + 2, k)
    car(co, k, M, (front + rear) / 2, rear - front, { { at = front }, { k + 2, k + 3 } })
  end
  local k = 7 + 2 * tr.N
  art, own = bogie_centre(k, k), bogie_centre(k + 2, k)
  car(co, k, 1.5 * M, own - (own - art) / 3, own - art, { { at = art }, { k + 2, k + 3 } })
  power_car(n - 3)
  return train.new { cars = cars, front = opts.front, coupler = false,
                     contact = contact.rigid { rail = opts.rail, g = 0 } }
end

return hslm_train
