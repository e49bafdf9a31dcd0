-- A train: rail vehicles in a row, each car body coupled to the next
-- (docs/model.md "Train of several cars").
--
-- Car k (k = 1 at the front) is built by its type, a vehicle of ttb.vehicles
-- (by default car3d: car body, two bogies, four wheelsets, its own
-- suspensions, contact and gravity; or car2d, articulated2d, sprung_mass),
-- with the coordinate prefix "c<k>_" and its front axle at
--   x_k(t) = x_front(t) - s_k,
-- s_k the distance from the train's first axle back to the car's first axle.
-- Unless a car gives s_k (`at`), the cars follow one another coupler to
-- coupler: with l_j the length of car j over its couplers and o_j the
-- distance from its front coupler back to its first axle,
--   s_1 = 0,   s_(k+1) = s_k - o_k + l_k + o_(k+1).
-- Between the rear coupler of car k and the front coupler of car k+1 a
-- coupler (spring and parallel damper, ttb.suspension) acts on the car
-- bodies' motions at the coupler points, at height h from their centres:
--   vertical  e = (r_y + x_r theta_z)_k - (r_y + x_f theta_z)_(k+1)        (k_v, c_v)
--   lateral   e = (r_z + h theta_x)_k - (r_z + h theta_x)_(k+1)            (k_l, c_l)
-- (the lateral one only when k_l is given: cars in the vertical plane have
-- none), with x_f = a_1 + o and x_r = x_f - l the coupler offsets from the
-- car body's centre, a_1 = car:axle_offset() the car's first axle ahead of
-- its centre (l_b + l_w for car3d and car2d; ttb.vehicles.base).
-- A car type is a table:
--   p         the parameters of its builder (masses, inertias, suspensions,
--             axle offsets, ...)
--   length    l, over the couplers;  overhang  o, front coupler to first axle
--   build     (optional) the builder, a function(opts) making the car from
--             prefix, front, g, contact, p and ahead (the car built before
--             it, nil for the first: an articulated car rests on a bogie of
--             the car ahead), returning a vehicle (ttb.vehicles.base);
--             default ttb.vehicles.car3d's new.
-- The train adds every energy when built.
local car3d = require "ttb.vehicles.car3d"
local suspension = require "ttb.suspension"

local train = {}

-- opts: cars = { { type = car_type, at = s_k (optional), prefix = (optional) }, ... },
-- front (x of the first axle, a function of t), g, contact (ttb.contact),
-- coupler = { k_v, c_v, k_l, c_l, h } (between every two cars; k_l and c_l
-- optional), or false for
-- cars joined otherwise (articulated cars sharing bogies) or not at all.
-- Returns { cars[k] (vehicles), at[k] (s_k), axles (every wheelset position
-- x(t), front to back), length (first to last axle), mass, couplers[k] (the
-- vertical and lateral elements between cars k and k+1) }.
function train.new(opts)
  local cars = opts.cars
  if type(cars) ~= "table" or #cars == 0 then fail("train: cars must be a list of one car or more") end
  local coupler = opts.coupler
  if #cars > 1 and type(coupler) ~= "table" and coupler ~= false then
    fail("train: coupler = { k_v, c_v, k_l, c_l, h } (or false) is required for more than one car")
  end
  local made = { cars = {}, at = {}, axles = {}, couplers = {}, mass = 0 }
  local s = 0
  for k, spec in ipairs(cars) do
    local ty = spec.type
    if type(ty) ~= "table" or type(ty.p) ~= "table" then
      fail("train: car " .. k .. " needs a type with its parameters p")
    end
    if spec.at then
      s = spec.at
    elseif k > 1 then
      local prev = cars[k - 1].type
      s = s - prev.overhang + prev.length + ty.overhang
    end
    local build = ty.build or car3d.new
    local car = build { prefix = spec.prefix or ("c" .. k .. "_"), front = opts.front - s,
                        g = opts.g, contact = opts.contact, p = ty.p, ahead = made.cars[k - 1] }
    made.cars[k], made.at[k] = car, s
    made.mass = made.mass + car.mass
    for _, x in ipairs(car.x) do made.axles[#made.axles + 1] = x end
  end
  made.length = opts.front - made.axles[#made.axles]
  for k = 1, coupler and #cars - 1 or 0 do
    for _, c in ipairs { k, k + 1 } do
      if type(made.cars[c].axle_offset) ~= "function" then
        fail("train: car " .. c .. "'s builder must return a vehicle with :axle_offset() (ttb.vehicles.base)")
      end
    end
    local ahead, behind = cars[k].type, cars[k + 1].type
    local x_rear = made.cars[k]:axle_offset() + ahead.overhang - ahead.length
    local x_front = made.cars[k + 1]:axle_offset() + behind.overhang
    local a, b = made.cars[k].car, made.cars[k + 1].car
    made.couplers[k] = {
      vertical = suspension.vertical { k = coupler.k_v, c = coupler.c_v, upper = a, lower = b,
                                       x_upper = x_rear, x_lower = x_front, z = 0 },
    }
    if coupler.k_l ~= nil then
      made.couplers[k].lateral = suspension.lateral { k = coupler.k_l, c = coupler.c_l, upper = a,
                                                      lower = b, y_upper = coupler.h,
                                                      y_lower = coupler.h }
    end
  end
  return made
end

return train
