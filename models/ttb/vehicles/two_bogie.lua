-- A car body on two bogies of two wheelsets each, the frame of ttb.vehicles.car3d
-- and ttb.vehicles.car2d (docs/language.md "Vehicles and contact").
--
-- Geometry: bogie j at x_bj = +l_b (j = 1, front) / -l_b (j = 2) from the car
-- body's centre, wheelset k = 2 (j - 1) + i at x_wk = +l_w (i = 1, leading) /
-- -l_w (i = 2) from its bogie's centre, the car's first axle at the front
-- position x_front(t), so wheelset k is at
--   x_k = x_front - (l_b - x_bj) - (l_w - x_wk):
--   x_1 = x_front, x_2 = x_front - 2 l_w, x_3 = x_front - 2 l_b,
--   x_4 = x_front - 2 l_b - 2 l_w,
-- and the first axle is a_1 = l_b + l_w ahead of the car body's centre.
-- Assembly, in this order (the generator's output follows the order of the
-- energies): the car body; for each bogie its body and the secondary
-- suspension to the car at x_bj; for each of its wheelsets the body the
-- contact makes of it (ttb.contact: free, or following the rails), the
-- primary suspension from the bogie at x_wk, and the contact's energies.
-- Every body carries its weight g m r_y. Mass m_c + 2 m_b + 4 m_w.
-- A kind gives the bodies and the suspensions:
--   kind.car(pre), kind.bogie(pre, j)        rigid_body specs
--   kind.wheelset(pre, k, x, c)              the wheelset's spec (before the contact's)
--   kind.secondary(car, bogie, x_bj)         adds the secondary suspension
--   kind.primary(bogie, ws, x_wk)            adds the primary suspension, returns
--                                            its elements { force, z } on ws
local base = require "ttb.vehicles.base"

local two_bogie = {}

-- opts: prefix (""), front, g, contact (ttb.contact), p (with m_c, m_b, m_w,
-- l_b, l_w and what the kind reads).
function two_bogie.build(opts, kind)
  local p, pre, g, c = opts.p, opts.prefix or "", opts.g, opts.contact
  if type(p) ~= "table" then fail("vehicle: p must be the table of the vehicle's parameters") end
  if type(c) ~= "table" or type(c.attach) ~= "function" then
    fail("vehicle: contact must be a contact law of ttb.contact (hertz, unilateral or rigid)")
  end
  local v = base.vehicle(p.l_b + p.l_w)
  v.car = base.body(kind.car(pre), g)
  for j, x_b in ipairs { p.l_b, -p.l_b } do
    local bogie = base.body(kind.bogie(pre, j), g)
    v.bogies[j] = bogie
    kind.secondary(v.car, bogie, x_b)
    for i, x_w in ipairs { p.l_w, -p.l_w } do
      local k = 2 * (j - 1) + i
      local x = opts.front - (p.l_b - x_b) - (p.l_w - x_w)
      local ws = base.body(c:wheelset(kind.wheelset(pre, k, x, c), x), g)
      base.on_rail(v, k, c, ws, x, kind.primary(bogie, ws, x_w))
    end
  end
  v.mass = p.m_c + 2 * p.m_b + 4 * p.m_w
  return v
end

return two_bogie
