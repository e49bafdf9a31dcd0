-- The paper's train-track-bridge system in a magnetic field (docs/model.md),
-- shared by models/ttbi.lua (Hertz contact) and models/ttbi_rigid.lua (rigid).
--
-- One vehicle (ttb.vehicles.car3d: car body, two bogies, four wheelsets) crosses two
-- parallel simply supported bridge beams of span L, right (s = +1) and left
-- (s = -1), each under its own layered track (ttb.track: rail, sleeper layer,
-- ballast layer, bridge beam, n = 4 sine modes per layer, 32 DOF over both
-- sides). The beams differ only in I_b (paper Table 5: f_1 = 0.904 / 0.937 Hz).
-- The front wheelset is at x_1 = v t, entering the span at t = 0; the run ends
-- at t = 2 L / v (x_1 / L = 2, the train well past the bridge).
-- A longitudinal magnetic field stiffens both bridge beams (ttb.magnetic):
--   V += 1/2 kappa_m sum_i (i pi/L)^2 beta_i^2,
--   kappa_m = H_m D_b / L^2, D_b = E_b h_mag^3 / (12 (1 - nu_b^2)).
-- Bridge damping c_bb = 2 xi_b mu_b omega_b1 per beam, omega_b1 its own bare
-- first circular frequency (without track or field).
--
-- Names: the parameter table of docs/model.md has two different h_b, the secondary lateral
-- spring's height above the bogie centre (0.3 m) and the thickness of the
-- magnetised beam in eq. 6 (0.9 m); here they are h_bg and h_mag. The bridge
-- beams' second moments are I_bR and I_bL (not to be read as the bogie's I_bx).
-- Gravity acts on the train only: the track and bridge coordinates are
-- measured from their own equilibrium under self-weight.
--
-- Track irregularity (paper eq. 10, Figs. 12-14): the vertical profile of
-- each rail, zeta_R(x) and zeta_L(x) (up positive, x from the bridge's
-- entry), raises the rail top under every wheel, u_s = w_r,s(x_k, t) +
-- zeta_s(x_k) (ttb.contact); both are inputs given at run time
-- (`ttb run ttbi --input zeta_R=rails.csv --input zeta_L=rails.csv`), zero
-- when not given (smooth rails, Figs. 4-11).
--
-- Outputs (docs/model.md, "Start and reported quantities"): train motions
-- relative to the initial static equilibrium on rigid track; contact forces
-- in compression (N), P_ks for wheelset k and side s, and the wheel-unloading
-- ratio dQ_ks = (Q0 - P_ks) / Q0, Q0 = g (m_c + 2 m_b + 4 m_w) / 8 the static
-- wheel load (1 when the wheel lifts off, negative when it is loaded beyond
-- Q0); with unilateral contact the compression delta_ks (m, positive in
-- contact), an event output whose zero crossings are the losses and regains
-- of contact; bridge midspan
-- deflections (up positive, so a loaded beam is negative) and accelerations;
-- daf_signed_{right,left} = w_b(L/2, t) / w_st with w_st = F L^3 / (48 E_b I_b),
-- F = g (m_c + 2 m_b + 4 m_w) / 2 the share of each beam: the DAF of a beam is
-- max_t |daf_signed|. x1_over_L = v t / L is the paper's time axis.
local track = require "ttb.track"
local magnetic = require "ttb.magnetic"
local car3d = require "ttb.vehicles.car3d"
local contact = require "ttb.contact"

local ttbi = {}

-- The paper's car (an ICE-type power car; per single spring or damper) and
-- its speed, as a table for params (no parameter marked for fitting): the
-- paper's model and models/fe_ttbi_car.lua (the car on a finite-element
-- track) declare the same car.
function ttbi.car_values()
  return {
    m_c   = { 48000,  "kg",     "car body mass" },
    I_cx  = { 1.15e5, "kg m^2", "car body roll inertia" },
    I_cz  = { 2.7e6,  "kg m^2", "car body pitch inertia" },
    m_b   = { 3200,   "kg",     "bogie mass" },
    I_bx  = { 3200,   "kg m^2", "bogie roll inertia" },
    I_bz  = { 7200,   "kg m^2", "bogie pitch inertia" },
    m_w   = { 2400,   "kg",     "wheelset mass" },
    I_wx  = { 1200,   "kg m^2", "wheelset roll inertia" },
    l_b   = { 8.75,   "m",      "half distance between the bogie centres" },
    l_w   = { 1.25,   "m",      "half wheelbase of a bogie" },
    a     = { 1.0,    "m",      "half lateral distance of the secondary springs" },
    d_p   = { 1.0,    "m",      "half lateral distance of the primary springs" },
    b     = { 0.75,   "m",      "half distance between the wheel-rail contact points" },
    h_c   = { 0.8,    "m",      "secondary lateral spring below the car body centre" },
    h_bg  = { 0.3,    "m",      "secondary lateral spring above the bogie centre (the paper's h_b)" },
    h_w   = { 0.1,    "m",      "primary lateral spring below the bogie centre" },
    g     = { 9.81,   "m/s^2",  "gravitational acceleration" },
    k_wy  = { 1.04e6, "N/m",    "primary vertical stiffness" },
    c_wy  = { 5.0e4,  "N s/m",  "primary vertical damping" },
    k_wz  = { 3.0e6,  "N/m",    "primary lateral stiffness" },
    c_wz  = { 0,      "N s/m",  "primary lateral damping" },
    k_by  = { 4.0e5,  "N/m",    "secondary vertical stiffness" },
    c_by  = { 6.0e4,  "N s/m",  "secondary vertical damping" },
    k_bz  = { 4.8e5,  "N/m",    "secondary lateral stiffness" },
    c_bz  = { 3.0e4,  "N s/m",  "secondary lateral damping" },
    k_Hz  = { 1.0e7,  "N/m",    "lateral wheelset grounding spring" },
    v     = { 7.232,  "m/s",    "train speed (0.1 v_cr, v_cr = 72.32 m/s)" },
  }
end

-- The reconstructed parameter set shared by both contact variants.
function ttbi.parameters()
  local spec = ttbi.car_values()
  spec.c_by.fit = true
  for name, value in pairs {
    -- track (Zhai, Wang & Lin 2004; per rail seat)
    E_r   = { 2.059e11, "Pa",   "rail Young's modulus" },
    I_r   = { 3.217e-5, "m^4",  "rail second moment of area" },
    mu_r  = { 60.64,  "kg/m",   "rail mass per length" },
    c_r   = { 0,      "N s/m^2", "rail viscous damping per length" },
    l_s   = { 0.6,    "m",      "sleeper spacing" },
    m_s   = { 125.5,  "kg",     "sleeper mass per rail seat" },
    m_ba  = { 531.4,  "kg",     "ballast mass per rail seat" },
    k_p   = { 6.5e7,  "N/m",    "rail pad stiffness per rail seat" },
    c_p   = { 7.5e4,  "N s/m",  "rail pad damping per rail seat" },
    k_b   = { 1.3775e8, "N/m",  "ballast stiffness per rail seat" },
    c_b   = { 5.88e4, "N s/m",  "ballast damping per rail seat" },
    k_f   = { 7.75e7, "N/m",    "ballast-bridge (subgrade) stiffness per rail seat" },
    c_f   = { 3.115e4, "N s/m", "ballast-bridge (subgrade) damping per rail seat" },
    -- bridge and field
    L     = { 50,     "m",      "bridge span" },
    E_b   = { 2.1e11, "Pa",     "bridge beam Young's modulus" },
    mu_b  = { 18000,  "kg/m",   "bridge beam mass per length" },
    I_bR  = { 0.1774, "m^4",    "right bridge beam second moment of area" },
    I_bL  = { 0.1906, "m^4",    "left bridge beam second moment of area" },
    xi_b  = { 0.02,   "1",      "bridge damping ratio (first mode)", fit = true },
    h_mag = { 0.9,    "m",      "beam thickness in the magnetic stiffness D_b (the paper's h_b)", fit = true },
    nu_b  = { 0.3,    "1",      "bridge Poisson ratio" },
    H_m   = { 0,      "1",      "dimensionless magnetic field intensity" },
  } do
    spec[name] = value
  end
  return params(spec)
end

-- The rail profiles, { [1] = zeta_R, [-1] = zeta_L }, for ttb.contact.
function ttbi.irregularity()
  return {
    [1] = input("zeta_R", "m", "vertical irregularity of the right rail (up positive) at x from the bridge's entry"),
    [-1] = input("zeta_L", "m", "vertical irregularity of the left rail (up positive) at x from the bridge's entry"),
  }
end

-- The two sides of track and bridge, each in `modes` sine modes per layer
-- (default 4), with the field on the beams: sides[1] right, sides[-1] left.
function ttbi.sides(p, modes)
  local sides = {}
  for _, s in ipairs { 1, -1 } do
    local I_b = s == 1 and p.I_bR or p.I_bL
    local side = track.layered {
      name = s == 1 and "R" or "L", L = p.L, modes = modes or 4, l_s = p.l_s,
      rail = { EI = p.E_r * p.I_r, mu = p.mu_r, c = p.c_r },
      sleeper = { m = p.m_s }, ballast = { m = p.m_ba },
      bridge = { EI = p.E_b * I_b, mu = p.mu_b, xi = p.xi_b },
      rail_sleeper = { k = p.k_p, c = p.c_p },
      sleeper_ballast = { k = p.k_b, c = p.c_b },
      ballast_bridge = { k = p.k_f, c = p.c_f },
    }
    magnetic.field(side.bridge, { H_m = p.H_m, E = p.E_b, h = p.h_mag, nu = p.nu_b })
    side.I_b = I_b
    sides[s] = side
  end
  return sides
end

-- Table 5 (paper eqs. 7-9): bare bridge beam frequencies with the field,
--   omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b,
-- and critical speeds v_cr,j = d f_j (i = 1), d the distance between the
-- outer axles of a car.
function ttbi.bridge_reports(p, sides, d)
  local kappa = magnetic.kappa { H_m = p.H_m, E = p.E_b, h = p.h_mag, nu = p.nu_b, L = p.L }
  for _, s in ipairs { 1, -1 } do
    local S = s == 1 and "R" or "L"
    for j = 1, 4 do
      local k = j * pi / p.L
      local f = sqrt((p.E_b * sides[s].I_b * k ^ 4 + kappa * k ^ 2) / p.mu_b) / (2 * pi)
      report("f_" .. S .. j, f, "Hz")
      report("vcr_" .. S .. j, d * f, "m/s")
    end
  end
end

-- Hertz's unilateral contact for the paper's car (docs/bridges.md
-- "Unilateral contact"): make_contact for ttbi.assemble, with the parameter
-- C_H = 9.1075e10 N/m^1.5 (tangent stiffness k_H = 1.3e9 N/m at the static
-- wheel load Q0 = g M / 8) and the rails' irregularity inputs.
function ttbi.unilateral_contact(p)
  local pc = params {
    C_H = { 9.1075e10, "N/m^1.5", "Hertz contact constant per wheel, P = C_H delta^(3/2)" },
  }
  return function(rails)
    return contact.unilateral { rails = rails, C_H = pc.C_H, k_Hz = p.k_Hz, b = p.b,
                                Q0 = p.g * (p.m_c + 2 * p.m_b + 4 * p.m_w) / 8,
                                zeta = ttbi.irregularity() }
  end
end

-- The paper's layout (docs/model.md): ttbi.sides, the front wheelset
-- entering the span at t = 0, the run ending at x_1 = 2 L. Returns the sides,
-- the front position x_1(t) and the duration.
function ttbi.paper_layout(p)
  return ttbi.sides(p), p.v * t, 2 * p.L / p.v
end

-- Builds the system with p from ttbi.parameters() and the contact returned
-- by make_contact(rails), rails = { [1] = right rail, [-1] = left rail }, on
-- the track and bridge of layout(p) (default ttbi.paper_layout; another
-- returns the same: sides with rail and midspan(), and I_b for the DAF and
-- the Table 5 reports when the bridge is the paper's beam).
function ttbi.assemble(p, make_contact, layout)
  local sides, front, t_end = (layout or ttbi.paper_layout)(p)
  local contact = make_contact { [1] = sides[1].rail, [-1] = sides[-1].rail }
  local train = car3d.new { front = front, g = p.g, contact = contact, p = p }

  duration(t_end)

  local car = train.car
  output("car_disp", car.y, "m", { relative = true })
  output("car_vel", dot(car.y), "m/s")
  output("car_acc", ddot(car.y), "m/s^2")
  output("car_pitch", car.pitch, "rad", { relative = true })
  output("car_roll", car.roll, "rad", { relative = true })
  output("car_lateral", car.z, "m", { relative = true })
  for j, bogie in ipairs(train.bogies) do
    output("bogie" .. j .. "_disp", bogie.y, "m", { relative = true })
  end
  for k, ws in ipairs(train.wheelsets) do
    output("wheelset" .. k .. "_disp", ws.y, "m", { relative = true })
  end
  local Q0 = p.g * train.mass / 8
  for k = 1, #train.wheelsets do
    for _, s in ipairs { 1, -1 } do
      local S = s == 1 and "R" or "L"
      output("P" .. k .. S, train.contact_force[k][s], "N")
      output("dQ" .. k .. S, 1 - train.contact_force[k][s] / Q0, "1")
      if train.compression[k] then
        output("delta" .. k .. S, train.compression[k][s], "m", { event = true })
      end
    end
  end
  local F = p.g * train.mass / 2
  for _, s in ipairs { 1, -1 } do
    local side, name = sides[s], s == 1 and "right" or "left"
    local w = side:midspan()
    output("midspan_" .. name, w, "m")
    output("midspan_acc_" .. name, ddot(w), "m/s^2")
    if side.I_b then
      output("daf_signed_" .. name, w / (F * p.L ^ 3 / (48 * p.E_b * side.I_b)), "1")
    end
  end
  output("x1_over_L", front / p.L, "1")

  if sides[1].I_b then ttbi.bridge_reports(p, sides, 2 * p.l_b + 2 * p.l_w) end
  return { sides = sides, train = train, contact = contact }
end

return ttbi
