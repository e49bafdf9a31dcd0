-- A sprung mass crossing a bridge given by its modes (ttb.modal_bridge, one
-- rail line "C"), beside the same sprung mass crossing the built-in simply
-- supported beam (ttb.beam): given the beam's sine modes as a mode file
-- (ttb run modal_crossing --modes bridge=MODES.csv,SHAPES.csv), the two
-- respond alike (docs/bridges.md "Bridges from modes").
--
-- Each of the two (ttb.vehicles.sprung_mass on ttb.contact.rigid): a wheel
-- of mass m_w that follows the deck at x = v t (a moving mass) and a body of
-- mass M on a spring k and damper c over it:
--   T = 1/2 M z'^2 + 1/2 m_w (d/dt w(v t))^2,
--   V = 1/2 k (z - w(v t))^2 + M g z + m_w g w(v t),
--   D = 1/2 c (z' - d/dt w(v t))^2,   d/dt w(v t) = w_t + v w_x.
-- Built-in beam (ttb.beam): w(x) = sum_j sqrt(2/L) sin(j pi x/L) q_j,
--   T_b = 1/2 mu sum q_j'^2, V_b = 1/2 EI sum (j pi/L)^4 q_j^2, D_b = 1/2 c_b sum q_j'^2.
-- Modal bridge: w(x) = sum_j phi_j(x) beta_j with f_j, m_j, zeta_j and the
-- shapes phi_j from the mode file. The sine modes in that form:
--   phi_j = sin(j pi x/L), m_j = mu L / 2, 2 pi f_j = (j pi/L)^2 sqrt(EI/mu),
--   zeta_j = c_b / (2 mu 2 pi f_j)   (then beta_j = sqrt(2/L) q_j).
local beam = require "ttb.beam"
local modal = require "ttb.modal_bridge"
local contact = require "ttb.contact"
local sprung_mass = require "ttb.vehicles.sprung_mass"

local MODES = 4

local p = params {
  L   = { 30,       "m",       "span" },
  EI  = { 4.8125e9, "N m^2",   "bending stiffness of the built-in beam" },
  mu  = { 1000,     "kg/m",    "mass per length of the built-in beam" },
  c_b = { 500,      "N s/m^2", "viscous damping per length of the built-in beam" },
  M   = { 2e4,      "kg",      "sprung body mass" },
  m_w = { 2e3,      "kg",      "wheel (unsprung) mass" },
  k   = { 2e6,      "N/m",     "suspension stiffness" },
  c   = { 4e4,      "N s/m",   "suspension damping" },
  g   = { 9.81,     "m/s^2",   "gravity" },
  v   = { 25,       "m/s",     "speed" },
}

local x = p.v * t

-- The sprung mass over a deck (ttb.vehicles.sprung_mass), its wheel in rigid
-- contact with the deck's rail line.
local function vehicle(name, deck)
  return sprung_mass.new {
    y = "z_" .. name, meaning = "body displacement over the " .. name .. " bridge (up)",
    front = x, g = p.g, contact = contact.rigid { rail = deck, g = p.g },
    p = { M = p.M, m_w = p.m_w, k = p.k, c = p.c },
  }
end

local b = beam.simply_supported { name = "beam", L = p.L, EI = p.EI, mu = p.mu, c = p.c_b,
                                  modes = MODES }
include(b)
local bridge = modal.bridge { name = "bridge", modes = MODES, lines = { "C" } }
include(bridge)

local z_beam = vehicle("beam", b).car.y
local z_modal = vehicle("modal", bridge:line("C")).car.y

duration(p.L / p.v)

output("midspan_beam", b:w(p.L / 2), "m")
output("midspan_modal", bridge:line("C"):w(p.L / 2), "m")
output("body_acc_beam", ddot(z_beam), "m/s^2")
output("body_acc_modal", ddot(z_modal), "m/s^2")
output("wheel_beam", b:w(x), "m")
output("wheel_modal", bridge:line("C"):w(x), "m")
