-- A car of an articulated train in the vertical plane (docs/hslm.md
-- "Coupled trains"): a car body on two supports, each a bogie it builds or
-- the rear bogie of the car ahead (Jacobs bogies shared by two car bodies).
--
-- Bodies (each a ttb.rigid_body in bounce y, up, and pitch theta, nose up):
--   car body c: mass m_c, inertia m_c r^2, centre of mass x_c behind the
--     car's first axle; it rests at each of its two supports a_j (behind the
--     first axle) on a secondary spring-damper (k_s, c_s):
--       e = (y_c + (x_c - a_j) theta_c) - y_bj
--   bogie b (built): mass m_b, inertia I_b, two wheelsets at o_1, o_2 behind
--     the first axle, its centre a_j = (o_1 + o_2) / 2, on primary
--     spring-dampers (k_p, c_p):  e = (y_b + (a_j - o_i) theta_b) - y_w
--   wheelset: mass m_w on the contact (ttb.contact on one rail line; rigid:
--     it follows the deck under it, y_w = u(x_k), so T = 1/2 m_w (du/dt)^2
--     brings the moving mass into the deck's equations).
-- Every mass, inertia, stiffness and damping is multiplied by scale. The
-- car has no gravity of its own (with g given, every body has its weight).
-- The first axle is a_1 = x_c ahead of the car body's centre.
local base = require "ttb.vehicles.base"
local suspension = require "ttb.suspension"

local articulated2d = {}

-- opts: prefix, front (x of the car's first axle), contact (ttb.contact on
-- one rail line), g (optional), ahead (the car built before it, whose last
-- bogie a support { at } rests on),
-- p = { kind = { m_w, m_b, I_b, k_p, c_p, k_s, c_s }, m_c, x_c, r, scale,
--       supports = { s_1, s_2 } }, s_j = { axles = { o_1, o_2 } } for a bogie
-- the car builds or { at = a_j } for the rear bogie of the car ahead.
-- Returns a vehicle (ttb.vehicles.base): car, bogies (its own), wheelsets,
-- x, contact_force, compression (unilateral), mass, :axle_offset().
function articulated2d.new(opts)
  local p, pre, c, g = opts.p, opts.prefix, opts.contact, opts.g
  if type(c) ~= "table" or type(c.attach) ~= "function" or c.sides[1] ~= 0 then
    fail("articulated2d: contact must be a ttb.contact law on one rail line (rail = ...)")
  end
  local e, kind = p.scale, p.kind
  local v = base.vehicle(p.x_c)
  v.mass = p.m_c
  v.car = base.body({ name = pre .. "car body", m = e * p.m_c, I_z = e * p.m_c * p.r ^ 2,
                      y = pre .. "y", pitch = pre .. "theta" }, g)
  for _, s in ipairs(p.supports) do
    local bogie, at = nil, s.at
    if s.axles then
      local o1, o2 = s.axles[1], s.axles[2]
      at = (o1 + o2) / 2
      local id = pre .. "b" .. (#v.bogies + 1)
      bogie = base.body({ name = id, m = e * kind.m_b, I_z = e * kind.I_b,
                          y = id .. "_y", pitch = id .. "_theta" }, g)
      v.bogies[#v.bogies + 1] = bogie
      v.mass = v.mass + kind.m_b
      for _, o in ipairs { o1, o2 } do
        local x, k = opts.front - o, #v.x + 1
        local ws = base.body(c:wheelset({ name = pre .. "wheelset " .. k, m = e * kind.m_w,
                                          y = pre .. "w" .. k .. "_y" }, x), g)
        local primary = suspension.vertical { k = e * kind.k_p, c = e * kind.c_p, upper = bogie,
                                              lower = ws, x_upper = at - o, z = 0 }
        base.on_rail(v, k, c, ws, x, { primary })
        v.mass = v.mass + kind.m_w
      end
    else
      local ahead = opts.ahead
      if not (ahead and ahead.bogies[#ahead.bogies]) then
        fail("articulated2d: car " .. pre .. " rests on the car ahead, which has no bogie")
      end
      bogie = ahead.bogies[#ahead.bogies]
    end
    suspension.vertical { k = e * kind.k_s, c = e * kind.c_s, upper = v.car, lower = bogie,
                          x_upper = p.x_c - at, z = 0 }
  end
  return v
end

return articulated2d
