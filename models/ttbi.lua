-- Train-track-bridge interaction in a magnetic field, Hertz contact (docs/model.md;
-- Eroglu, Koc, Esen, IJMS 242 (2023) 108023).
--
-- Coordinates (56; 112 states): train 24 (ttb.vehicles.car3d: car r_cy, r_cz,
-- theta_cz, theta_cx; bogies r_bjy, r_bjz, theta_bjz, theta_bjx; wheelsets
-- r_wky, r_wkz, theta_wkx), track and bridge 32 (ttb.track, per side R/L:
-- rail, sleeper, ballast, bridge modes q1..q4).
-- Energies: the blocks' (see ttb/ttbi/system.lua for the whole system and
-- its parameter table), plus the contact: a linearised Hertz spring k_H per
-- wheel, V = 1/2 k_H [(r_wky - s b theta_wkx) - w_r,s(x_k, t) - zeta_s(x_k)]^2,
-- bilateral (no loss of contact); zeta_R, zeta_L are the rails' vertical
-- irregularities, inputs (--input zeta_R=FILE.csv), zero when not given.
-- The mass matrix is constant: the wheels carry their own mass.
local ttbi = require "ttb.ttbi.system"
local contact = require "ttb.contact"

local p = ttbi.parameters()
local pc = params {
  k_H = { 1.3e9, "N/m", "linearised Hertz contact stiffness per wheel" },
}

ttbi.assemble(p, function(rails)
  return contact.hertz { rails = rails, k_H = pc.k_H, k_Hz = p.k_Hz, b = p.b,
                        zeta = ttbi.irregularity() }
end)
