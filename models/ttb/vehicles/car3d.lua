-- The paper's rail vehicle in 3D: car body, two bogies, four wheelsets
-- (docs/model.md "Train", paper Table 1 and C.18), moving at the prescribed
-- front position x_front(t), on two rails (ttb.contact with rails).
--
-- Coordinates (prefix + name): car r_cy, r_cz, theta_cz (pitch), theta_cx (roll);
-- bogie j = 1 (front), 2 (rear) r_bjy, r_bjz, theta_bjz, theta_bjx; wheelset
-- k = 1..4 r_wky, r_wkz, theta_wkx, less what the contact constrains
-- (ttb.contact). 24 DOF with Hertz contact, 16 with rigid contact.
-- Geometry (ttb.vehicles.two_bogie): bogie j at x_bj = +l_b / -l_b from the
-- car centre, wheelset k at x_wk = +l_w (leading) / -l_w (trailing) from its
-- bogie's centre, so
--   x_1 = x_front, x_2 = x_front - 2 l_w, x_3 = x_front - 2 l_b,
--   x_4 = x_front - 2 l_b - 2 l_w.
-- Elements (ttb.suspension; s = +1 right, -1 left):
--   secondary vertical, per bogie and side at z = s a:
--     e = (r_cy + x_bj theta_cz - s a theta_cx) - (r_bjy - s a theta_bjx)     (k_by, c_by)
--   secondary lateral, per bogie and side (two equal springs), h_c below the
--     car centre, h_bg above the bogie centre:
--     e = r_cz - h_c theta_cx - r_bjz - h_bg theta_bjx                         (k_bz, c_bz)
--   primary vertical, per wheelset and side at z = s d_p:
--     e = (r_bjy + x_wk theta_bjz - s d_p theta_bjx) - (r_wky - s d_p theta_wkx)  (k_wy, c_wy)
--   primary lateral, per wheelset and side, h_w below the bogie centre:
--     e = r_bjz - h_w theta_bjx - r_wkz                                       (k_wz, c_wz)
-- T: the bodies' (ttb.rigid_body); gravity V = g (m_c r_cy + m_b sum r_bjy + m_w sum r_wky).
-- Coordinates are measured from the unloaded springs, so the static
-- equilibrium sags under gravity; the runtime starts from it.
-- The vehicle adds all its energies when built; a second car is a second call
-- with another prefix and front position (and, if it differs, parameter table).
local suspension = require "ttb.suspension"
local two_bogie = require "ttb.vehicles.two_bogie"

local car3d = {}

local SIDES = { 1, -1 }

local function kind(p)
  local k = {}
  function k.car(pre)
    return { name = pre .. "car body", m = p.m_c, I_x = p.I_cx, I_z = p.I_cz,
             y = pre .. "r_cy", z = pre .. "r_cz", pitch = pre .. "theta_cz", roll = pre .. "theta_cx" }
  end
  function k.bogie(pre, j)
    local id = pre .. "b" .. j
    return { name = pre .. "bogie " .. j, m = p.m_b, I_x = p.I_bx, I_z = p.I_bz,
             y = "r_" .. id .. "y", z = "r_" .. id .. "z",
             pitch = "theta_" .. id .. "z", roll = "theta_" .. id .. "x" }
  end
  function k.wheelset(pre, n)
    local wid = pre .. "w" .. n
    return { name = pre .. "wheelset " .. n, m = p.m_w, I_x = p.I_wx,
             y = "r_" .. wid .. "y", z = "r_" .. wid .. "z", roll = "theta_" .. wid .. "x" }
  end
  function k.secondary(car, bogie, x_b)
    for _, s in ipairs(SIDES) do
      suspension.vertical { k = p.k_by, c = p.c_by, upper = car, lower = bogie,
                            x_upper = x_b, z = s * p.a }
      suspension.lateral { k = p.k_bz, c = p.c_bz, upper = car, lower = bogie,
                           y_upper = -p.h_c, y_lower = p.h_bg }
    end
  end
  function k.primary(bogie, ws, x_w)
    local loads = {}
    for _, s in ipairs(SIDES) do
      loads[#loads + 1] = suspension.vertical { k = p.k_wy, c = p.c_wy, upper = bogie,
                                                lower = ws, x_upper = x_w, z = s * p.d_p }
      suspension.lateral { k = p.k_wz, c = p.c_wz, upper = bogie, lower = ws, y_upper = -p.h_w }
    end
    return loads
  end
  return k
end

-- opts: prefix (default ""), front (x_1(t)), g, contact (ttb.contact on two rails),
-- p: a table with m_c, I_cx, I_cz, m_b, I_bx, I_bz, m_w, I_wx, l_b, l_w, a,
--    d_p, h_c, h_bg, h_w, k_by, c_by, k_bz, c_bz, k_wy, c_wy, k_wz, c_wz.
-- Returns a vehicle (ttb.vehicles.base): car, bogies[j], wheelsets[k], x[k],
-- contact_force[k][s], compression[k][s] (unilateral contact), mass, :axle_offset().
function car3d.new(opts)
  if opts.contact and opts.contact.sides and opts.contact.sides[1] == 0 then
    fail("car3d: the contact must be on two rails (rails = { [1] = right, [-1] = left })")
  end
  return two_bogie.build(opts, kind(opts.p or {}))
end

return car3d
