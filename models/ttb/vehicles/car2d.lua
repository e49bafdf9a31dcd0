-- A rail vehicle in the vertical plane (docs/substructures.md "The coach"):
-- car body (bounce r_c, pitch theta_c), two bogies (r_bj, theta_bj), four
-- wheels (r_wk, their heights over the profile y_wk), all upward, over one
-- rail line (ttb.contact with rail = ...) at the front position x_front(t),
-- as one rail of a symmetric vehicle on a symmetric track carries it (the
-- masses, inertias and springs are the vehicle's halves).
--
-- Geometry (ttb.vehicles.two_bogie): bogie j at x_bj = +l_b / -l_b from the
-- car centre, wheel k at +l_w / -l_w from its bogie, so x_1 = x_front,
-- x_2 = x_front - 2 l_w, x_3 = x_front - 2 l_b, x_4 = x_front - 2 l_b - 2 l_w.
-- Elements (ttb.suspension): secondary (k_s, c_s) between the car at x_bj
-- and bogie j,
--   e = (r_c + x_bj theta_c) - r_bj;
-- primary (k_p, c_p) between bogie j at its wheel k and the wheel,
--   e = (r_bj + x_wk theta_bj) - r_wk;
-- the wheel-rail contact (ttb.contact: hertz, unilateral or rigid) on the
-- rail top u_k = w_rail(x_k, t) + zeta(x_k).
-- T = 1/2 (m_c r_c'^2 + I_c theta_c'^2 + m_b sum r_bj'^2 + I_b sum theta_bj'^2
-- + m_w sum r_wk'^2); gravity on every body. Coordinates count from the
-- unloaded springs; the runtime starts from the static equilibrium. A
-- wheel's coordinate counts from the profile under it, its height r_w =
-- y_wk + zeta(x_k) (a change of variables, the same motion): at y = 0 every
-- wheel touches the rail, where the equilibrium's Newton iteration starts.
-- With rigid contact the wheel follows the rail, r_wk = u_k (no coordinate).
-- Bounce and pitch over a rigid rail with rigid contact: the car on its
-- bogies' two series springs k = k_s k_p2 / (k_s + k_p2), k_p2 = 2 k_p, when
-- the bogies are light, omega_bounce^2 = 2 k / m_c, omega_pitch^2 =
-- 2 k l_b^2 / I_c (tests/models/test_car2d.c checks the full 6-DOF problem).
local suspension = require "ttb.suspension"
local two_bogie = require "ttb.vehicles.two_bogie"

local car2d = {}

local function kind(p)
  local k = {}
  local function body(name, m, I, y, y_meaning, pitch, pitch_meaning)
    return { name = name, m = m, I_z = I, y = coord(y, "m", y_meaning),
             pitch = coord(pitch, "rad", pitch_meaning) }
  end
  function k.car(pre)
    return body(pre .. "car body", p.m_c, p.I_c, pre .. "r_c", "car body bounce (up)",
                pre .. "theta_c", "car body pitch")
  end
  function k.bogie(pre, j)
    return body(pre .. "bogie " .. j, p.m_b, p.I_b, pre .. "r_b" .. j, "bogie " .. j .. " bounce (up)",
                pre .. "theta_b" .. j, "bogie " .. j .. " pitch")
  end
  function k.wheelset(pre, n, x, c)
    local spec = { name = pre .. "wheel " .. n, m = p.m_w }
    if c.follows then return spec end -- rigid contact: c:wheelset sets y = u_k
    spec.y = coord(pre .. "r_w" .. n, "m", "wheel " .. n .. " bounce (up) over the profile") + c:profile(x)
    return spec
  end
  function k.secondary(car, bogie, x_b)
    suspension.vertical { k = p.k_s, c = p.c_s, upper = car, lower = bogie, x_upper = x_b, z = 0 }
  end
  function k.primary(bogie, ws, x_w)
    return { suspension.vertical { k = p.k_p, c = p.c_p, upper = bogie, lower = ws,
                                   x_upper = x_w, z = 0 } }
  end
  return k
end

-- opts: prefix (""), front, g, contact (ttb.contact on one rail line:
--   hertz { rail, k_H, zeta }, unilateral { rail, C_H, Q0, zeta } or
--   rigid { rail, g, zeta }),
--   p = { m_c, I_c, m_b, I_b, m_w, l_b, l_w, k_s, c_s, k_p, c_p }.
-- Returns a vehicle (ttb.vehicles.base): car (car.y = r_c, car.pitch = theta_c),
-- bogies, wheelsets, x[k], contact_force[k][0], compression[k][0]
-- (unilateral), mass, :axle_offset().
function car2d.new(opts)
  if not (opts.contact and opts.contact.sides and opts.contact.sides[1] == 0) then
    fail("car2d: contact must be a ttb.contact law on one rail line (rail = ...)")
  end
  return two_bogie.build(opts, kind(opts.p or {}))
end

return car2d
