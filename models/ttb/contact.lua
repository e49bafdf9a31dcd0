-- Wheel-rail contact, the one protocol between every vehicle of
-- ttb.vehicles and every deck or track (docs/model.md "Wheel–rail contact",
-- docs/language.md "Vehicles and contact").
--
-- A rail is any object with :w(x), its deflection at the position x(t) (up
-- positive, zero where it has none): ttb.beam, a ttb.track's rail, a
-- ttb.modal_bridge line, a ttb.approach_track line, a ttb.fe_track (or one
-- of a fe.track3d's rails), or a table { w = function(self, x) ... end }.
-- A contact is made on
--   rails = { [1] = right, [-1] = left }: a 3D wheelset, wheels at lateral
--     offsets s b (s = +1 right, -1 left), zeta = { [1] = zeta_R,
--     [-1] = zeta_L } (default contact.smooth), a lateral spring k_Hz;
--   rail = one rail line: a vehicle in the vertical plane, one wheel per
--     wheelset (s = 0, b = 0), zeta a function of position (default none).
-- zeta_s(x) is the rail's vertical irregularity (Lua functions of the
-- position returning expressions: the hook for measured or generated
-- profiles), so the rail top under wheel s of a wheelset at x(t) is
--   u_s = w_s(x) + zeta_s(x),
-- and the wheel's height over it is r_s = r_wy - s b theta_wx (3D) or r_w.
-- With two rails the lateral motion is grounded by a spring k_Hz per
-- wheelset, e = r_wz (the paper has no lateral wheel-rail force).
--
-- hertz: the wheelset keeps its vertical motions; a linearised Hertz spring
--   k_H per wheel on e_s = r_s - u_s, no damping, no loss of contact
--   (bilateral). Contact force (compression positive) P_s = -k_H e_s.
-- unilateral: the nonlinear Hertz law on the compression
--   delta_s = delta_0 + u_s - r_s, delta_0 = (Q0 / C_H)^(2/3) (Q0 the static
--   wheel load, so that the wheels start in contact): P_s = C_H delta_s^(3/2)
--   while delta_s > 0 and P_s = 0 once the wheel lifts off (delta_s <= 0),
--   from V = 2/5 C_H max(delta_s, 0)^(5/2) (positive_power). The force is C^1
--   in delta (its slope 3/2 C_H delta^(1/2) vanishes at 0), never a tension.
--   c:compression(ws, x, s) is delta_s, an event output for the models: the
--   integrators locate its zero crossings, the losses and regains of contact.
-- rigid: the wheels follow the rails, r_s = u_s: with two rails
--   r_wy = (u_R + u_L) / 2,   theta_wx = (u_L - u_R) / (2 b),
--   with one r_w = u, substituted into the wheelset's energies (its T brings
--   the moving-mass terms, its weight a moving load). The contact forces
--   follow from the wheelset's own equations, with F_i the vertical forces of
--   the other elements on it at lateral offsets z_i:
--     P_R + P_L = m_w (r_wy'' + g) - sum F_i        (one rail: P = this sum)
--     P_L - P_R = (I_wx theta_wx'' + sum z_i F_i) / b
--
-- The protocol: every vehicle calls, for each wheelset (a ttb.rigid_body),
--   c:wheelset(spec, x)      the rigid_body.new spec, with the constrained motions
--   c:attach(ws, x)          adds the contact's energies for the body ws
--   c:force(ws, x, s, loads) P_s, loads = the elements { force, z } on ws
--   c:compression(ws, x, s)  delta_s (unilateral only)
--   c.sides                  the wheels' s: { 1, -1 } on two rails, { 0 } on one
--   c.follows                true when the wheels follow the rails (rigid)
-- and c:rail_top(x, s), c:profile(x, s) are u_s and zeta_s.
local contact = {}

local Base = {}
Base.__index = Base

local function zero() return 0 end

contact.smooth = { [1] = zero, [-1] = zero }

local function is_rail(r) return type(r) == "table" and type(r.w) == "function" end

local function new(opts, methods)
  local c = setmetatable({}, methods)
  if opts.rail ~= nil then
    if opts.rails ~= nil then fail("contact: give rails (two) or rail (one line), not both") end
    if not is_rail(opts.rail) then fail("contact: rail must be an object with :w(x)") end
    local zeta = opts.zeta or zero
    if type(zeta) ~= "function" then fail("contact: zeta of one rail must be a function of x") end
    c.rails, c.zeta, c.b, c.sides = { [0] = opts.rail }, { [0] = zeta }, 0, { 0 }
    return c
  end
  c.rails, c.b, c.k_Hz, c.sides = opts.rails, opts.b, opts.k_Hz, { 1, -1 }
  if not (type(c.rails) == "table" and is_rail(c.rails[1]) and is_rail(c.rails[-1])) then
    fail("contact: rails must be { [1] = right rail, [-1] = left rail }, objects with :w(x) (or rail = one line)")
  end
  require_nonnegative(c.b, "half contact distance b")
  require_nonnegative(c.k_Hz, "lateral contact stiffness k_Hz")
  c.zeta = opts.zeta or contact.smooth
  if not (type(c.zeta) == "table" and c.zeta[1] and c.zeta[-1]) then
    fail("contact: zeta must be { [1] = right profile, [-1] = left profile }")
  end
  return c
end

-- The profile and the rail top under wheel s of a wheelset at x.
function Base:profile(x, s) return self.zeta[s or 0](x) end

function Base:rail_top(x, s)
  return self.rails[s or 0]:w(x) + self:profile(x, s)
end

-- The height of wheel s of the wheelset ws.
function Base:height(ws, s) return ws:vertical_at(0, s * self.b) end

function Base:lateral(ws)
  if self.sides[1] ~= 0 then spring(self.k_Hz, 0, ws:lateral_at(0)) end
end

function Base:wheelset(spec) return spec end

-- hertz and unilateral: the law on every wheel, then the lateral spring.
function Base:attach(ws, x)
  for _, s in ipairs(self.sides) do self:law(self:height(ws, s), x, s) end
  self:lateral(ws)
end

local Hertz = setmetatable({}, Base)
Hertz.__index = Hertz

-- opts: rails or rail, k_H, k_Hz and b (two rails), zeta (default smooth).
function contact.hertz(opts)
  local c = new(opts, Hertz)
  c.k_H = opts.k_H
  require_nonnegative(c.k_H, "Hertz contact stiffness k_H")
  return c
end

function Hertz:elongation(ws, x, s)
  return self:height(ws, s) - self:rail_top(x, s)
end

function Hertz:law(r, x, s) spring(self.k_H, 0, r - self:rail_top(x, s)) end

function Hertz:force(ws, x, s)
  return -self.k_H * self:elongation(ws, x, s)
end

local Unilateral = setmetatable({}, Base)
Unilateral.__index = Unilateral

-- opts: rails or rail, C_H (N/m^1.5), Q0 (N, default 0), k_Hz and b (two
-- rails), zeta (default smooth).
function contact.unilateral(opts)
  local c = new(opts, Unilateral)
  c.C_H = opts.C_H
  require_nonnegative(c.C_H, "Hertz contact constant C_H")
  local Q0 = opts.Q0 or 0
  require_nonnegative(Q0, "static wheel load Q0")
  c.delta_0 = Q0 == 0 and 0 or (Q0 / c.C_H) ^ (2 / 3)
  return c
end

function Unilateral:compression(ws, x, s)
  return self.delta_0 + self:rail_top(x, s) - self:height(ws, s)
end

function Unilateral:law(r, x, s)
  potential(2 / 5 * self.C_H * positive_power(self.delta_0 + self:rail_top(x, s) - r, 5 / 2))
end

function Unilateral:force(ws, x, s)
  return self.C_H * positive_power(self:compression(ws, x, s), 3 / 2)
end

local Rigid = setmetatable({}, Base)
Rigid.__index = Rigid
Rigid.follows = true

-- opts: rails or rail, k_Hz and b (two rails), g (for the contact forces),
-- zeta (default smooth).
function contact.rigid(opts)
  local c = new(opts, Rigid)
  c.g = opts.g
  return c
end

function Rigid:wheelset(spec, x)
  local constrained = {}
  for key, value in pairs(spec) do constrained[key] = value end
  if self.sides[1] == 0 then
    constrained.y = self:rail_top(x)
    return constrained
  end
  local uR, uL = self:rail_top(x, 1), self:rail_top(x, -1)
  constrained.y = (uR + uL) / 2
  constrained.roll = (uL - uR) / (2 * self.b)
  return constrained
end

function Rigid:attach(ws) self:lateral(ws) end

function Rigid:force(ws, _, s, loads)
  if self.g == nil then fail("contact.rigid: the contact forces need g") end
  local F, zF = 0, 0
  for _, l in ipairs(loads) do
    F = F + l.force
    zF = zF + l.z * l.force
  end
  local sum = ws.m * (ddot(ws.y) + self.g) - F
  if s == 0 then return sum end
  local diff = (ws.I_x * ddot(ws.roll) + zF) / self.b
  return (sum - s * diff) / 2
end

return contact
