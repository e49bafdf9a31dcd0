-- A rail vehicle in the vertical plane (docs/substructures.md "The coach"):
-- car body (bounce r_c, pitch theta_c), two bogies (r_bj, theta_bj), four
-- wheels (r_wk, their heights over the profile y_wk), all upward, over one rail line at the front position
-- x_front(t), as one rail of a symmetric vehicle on a symmetric track carries
-- it (the masses, inertias and springs are the vehicle's halves).
--
-- Geometry: bogie j at x_bj = +l_b / -l_b from the car centre, wheel k at
-- +l_w / -l_w from its bogie, so x_1 = x_front, x_2 = x_front - 2 l_w,
-- x_3 = x_front - 2 l_b, x_4 = x_front - 2 l_b - 2 l_w.
-- Elements: secondary (k_s, c_s) between the car at x_bj and bogie j,
--   e = (r_c + x_bj theta_c) - r_bj;
-- primary (k_p, c_p) between bogie j at its wheel k and the wheel,
--   e = (r_bj + x_wk theta_bj) - r_wk;
-- the wheel-rail contact on the compression delta_k = u_k - r_wk + delta_0
-- with the rail top u_k = w_rail(x_k, t) + zeta(x_k):
--   "hertz":      linearised, P_k = k_H delta_k (bilateral),
--                 V = k_H delta_k^2 / 2;
--   "unilateral": Hertz's law, P_k = C_H delta_k^(3/2) while delta_k > 0
--                 and 0 once the wheel lifts, V = 2/5 C_H max(delta_k, 0)^(5/2),
--                 delta_0 = (Q0 / C_H)^(2/3) the static compression (Q0 the
--                 static wheel load) so that the wheels start in contact.
-- Gravity on every body. Coordinates count from the unloaded springs; the
-- runtime starts from the static equilibrium. A wheel's coordinate counts
-- from the profile under it, its height r_w = y_wk + zeta(x_k) (a change
-- of variables, the same motion): at y = 0 every wheel touches the rail,
-- where the equilibrium's Newton iteration starts.
local vehicle2d = {}

-- opts: prefix (""), front, g, rail (an object with :w(x)), zeta (a function
--   of position, default none), contact = "hertz" | "unilateral",
--   p = { m_c, I_c, m_b, I_b, m_w, l_b, l_w, k_s, c_s, k_p, c_p,
--         k_H (hertz) or C_H, Q0 (unilateral) }.
-- Returns { x[k], contact_force[k], compression[k], body = { r_c, theta_c } }.
function vehicle2d.new(opts)
  local p, pre, g = opts.p, opts.prefix or "", opts.g
  local zeta = opts.zeta or function() return 0 end
  local v = { x = {}, contact_force = {}, compression = {} }
  local r_c = coord(pre .. "r_c", "m", "car body bounce (up)")
  local th_c = coord(pre .. "theta_c", "rad", "car body pitch")
  kinetic(p.m_c * dot(r_c) ^ 2 / 2 + p.I_c * dot(th_c) ^ 2 / 2)
  gravity(g, { { p.m_c, r_c } })
  v.body = { r_c = r_c, theta_c = th_c }
  local delta_0 = 0
  if opts.contact == "unilateral" then
    require_nonnegative(p.C_H, "Hertz contact constant C_H")
    delta_0 = (p.Q0 / p.C_H) ^ (2 / 3)
  elseif opts.contact == "hertz" then
    require_nonnegative(p.k_H, "contact stiffness k_H")
  else
    fail("vehicle2d: contact must be \"hertz\" or \"unilateral\"")
  end
  local k = 0
  for j, xb in ipairs { p.l_b, -p.l_b } do
    local r_b = coord(pre .. "r_b" .. j, "m", "bogie " .. j .. " bounce (up)")
    local th_b = coord(pre .. "theta_b" .. j, "rad", "bogie " .. j .. " pitch")
    kinetic(p.m_b * dot(r_b) ^ 2 / 2 + p.I_b * dot(th_b) ^ 2 / 2)
    gravity(g, { { p.m_b, r_b } })
    spring(p.k_s, p.c_s, r_c + xb * th_c - r_b)
    for _, xw in ipairs { p.l_w, -p.l_w } do
      k = k + 1
      local x = opts.front - (p.l_b - xb) - (p.l_w - xw)
      local y_w = coord(pre .. "r_w" .. k, "m", "wheel " .. k .. " bounce (up) over the profile")
      local r_w = y_w + zeta(x) -- the wheel's height
      kinetic(p.m_w * dot(r_w) ^ 2 / 2)
      gravity(g, { { p.m_w, r_w } })
      spring(p.k_p, p.c_p, r_b + xw * th_b - r_w)
      local delta = opts.rail:w(x) + zeta(x) - r_w + delta_0
      if opts.contact == "hertz" then
        potential(p.k_H * delta ^ 2 / 2)
        v.contact_force[k] = p.k_H * delta
      else
        potential(2 / 5 * p.C_H * positive_power(delta, 5 / 2))
        v.contact_force[k] = p.C_H * positive_power(delta, 3 / 2)
      end
      v.x[k], v.compression[k] = x, delta
    end
  end
  return v
end

return vehicle2d
