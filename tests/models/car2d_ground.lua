-- The coach of ttb.vehicles.car2d on a rigid ground line (a rail whose :w
-- is zero), the wheels in rigid contact (ttb.contact.rigid): six
-- coordinates, car body and bogies in bounce and pitch, for the test of its
-- natural frequencies against their closed forms (car2d_ground.sh).
local car2d = require "ttb.vehicles.car2d"
local contact = require "ttb.contact"

local p = params {
  m_c = { 16000, "kg", "car body" }, I_c = { 0.985e6, "kg m^2", "car body pitch" },
  m_b = { 1307.5, "kg", "bogie" }, I_b = { 738, "kg m^2", "bogie pitch" },
  m_w = { 906.5, "kg", "wheel" },
  l_b = { 9.5, "m", "half the bogie spacing" }, l_w = { 1.28, "m", "half the wheelbase" },
  k_s = { 4.3e5, "N/m", "secondary stiffness" }, c_s = { 2.0e4, "N s/m", "secondary damping" },
  k_p = { 1.22e6, "N/m", "primary stiffness" }, c_p = { 4.0e3, "N s/m", "primary damping" },
  g = { 9.81, "m/s^2", "gravity" }, v = { 20, "m/s", "speed" },
}
local ground = { w = function() return 0 end }
local coach = car2d.new {
  front = p.v * t, g = p.g, contact = contact.rigid { rail = ground, g = p.g },
  p = { m_c = p.m_c, I_c = p.I_c, m_b = p.m_b, I_b = p.I_b, m_w = p.m_w, l_b = p.l_b, l_w = p.l_w,
        k_s = p.k_s, c_s = p.c_s, k_p = p.k_p, c_p = p.c_p },
}
duration(1)
output("body", coach.car.y, "m")
output("P1", coach.contact_force[1][0], "N")
