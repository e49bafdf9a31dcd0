-- A sprung mass (docs/language.md "Vehicles and contact"): a body of mass M
-- on a spring k and damper c over a wheel of mass m_w at x(t), the wheel on
-- one rail line through ttb.contact (rigid: it follows the deck, a moving
-- mass; hertz or unilateral: a wheel coordinate of its own).
--   T = 1/2 M z'^2 + 1/2 m_w r_w'^2,
--   V = 1/2 k (z - r_w)^2 + M g z + m_w g r_w,   D = 1/2 c (z' - r_w')^2,
-- with r_w = u(x(t)) = w(x) + zeta(x) under rigid contact, so that
-- d/dt r_w = w_t + x' w_x. z and r_w count from the unloaded spring, up.
-- Over a rigid rail (rigid contact, w = 0) the body's natural frequency is
-- sqrt(k / M) / (2 pi); its static deflection M g / k.
local base = require "ttb.vehicles.base"
local rigid_body = require "ttb.rigid_body"
local suspension = require "ttb.suspension"

local sprung_mass = {}

-- opts: y (the body's coordinate name), meaning (its meaning, default
-- "sprung body displacement (up)"), front (x(t) of the wheel), g, contact
-- (ttb.contact on one rail line), p = { M, m_w, k, c }.
-- Returns a vehicle (ttb.vehicles.base): car (the body, car.y = z),
-- wheelsets[1], x[1], contact_force[1][0], compression[1][0] (unilateral),
-- mass, :axle_offset() (0).
function sprung_mass.new(opts)
  local p, c, x, g = opts.p, opts.contact, opts.front, opts.g
  if type(p) ~= "table" then fail("sprung_mass: p = { M, m_w, k, c } is required") end
  if type(c) ~= "table" or type(c.attach) ~= "function" or c.sides[1] ~= 0 then
    fail("sprung_mass: contact must be a ttb.contact law on one rail line (rail = ...)")
  end
  local v = base.vehicle(0)
  local name = opts.y or fail("sprung_mass: y, the body's coordinate name, is required")
  v.car = rigid_body.new { name = name, m = p.M,
                           y = coord(name, "m", opts.meaning or "sprung body displacement (up)") }
  local ws = rigid_body.new(c:wheelset({ name = name .. " wheel", m = p.m_w, y = name .. "_w" }, x))
  kinetic(v.car.T + ws.T)
  require_nonnegative(g, "sprung_mass: gravity g")
  potential(p.M * g * v.car.y + p.m_w * g * ws.y)
  local suspended = suspension.vertical { k = p.k, c = p.c, upper = v.car, lower = ws, z = 0 }
  base.on_rail(v, 1, c, ws, x, { suspended })
  v.mass = p.M + p.m_w
  return v
end

return sprung_mass
