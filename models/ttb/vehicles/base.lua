-- What every vehicle of ttb.vehicles shares (docs/language.md "Vehicles and
-- contact"): the table a builder returns, with its geometry behind a method,
-- and a body that carries its weight.
--
-- A vehicle is { car (its car body, a ttb.rigid_body), bogies[j],
-- wheelsets[k], x[k] (wheelset k's position x_k(t), front to back),
-- contact_force[k][s] (P_ks, compression positive, for the sides s of the
-- contact, ttb.contact: +1 right and -1 left on two rails, 0 on one line),
-- compression[k][s] (unilateral contact only), mass }, and
--   v:axle_offset()   a_1, the longitudinal offset of its first axle ahead of
--                     its car body's centre (ttb.train puts its couplers at
--                     a_1 + o and a_1 + o - l from the centre, o the overhang
--                     and l the length over the couplers).
-- A body: b = rigid_body.new(spec), its T included and, with g, its weight
-- V = g m r_y.
local rigid_body = require "ttb.rigid_body"

local base = {}

local Vehicle = {}
Vehicle.__index = Vehicle

function Vehicle:axle_offset() return self.first_axle end

-- A new vehicle whose first axle is a_1 ahead of its car body's centre.
function base.vehicle(a_1)
  return setmetatable({ bogies = {}, wheelsets = {}, x = {}, contact_force = {}, compression = {},
                        first_axle = a_1 }, Vehicle)
end

-- A rigid body with its kinetic energy and, when g is given, its weight.
function base.body(spec, g)
  local b = rigid_body.new(spec)
  include(b)
  if g ~= nil then b:gravity(g) end
  return b
end

-- Wheelset ws at x on the contact c (ttb.contact): its contact energies, and
-- its contact forces and compressions into v[k], loads the elements on ws.
function base.on_rail(v, k, c, ws, x, loads)
  c:attach(ws, x)
  v.wheelsets[k], v.x[k] = ws, x
  v.contact_force[k] = {}
  for _, s in ipairs(c.sides) do v.contact_force[k][s] = c:force(ws, x, s, loads) end
  if c.compression then
    v.compression[k] = {}
    for _, s in ipairs(c.sides) do v.compression[k][s] = c:compression(ws, x, s) end
  end
end

return base
