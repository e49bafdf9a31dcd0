-- Train-track-bridge interaction in a magnetic field, rigid wheel-rail contact
-- (docs/model.md, contact variant "rigid").
--
-- As models/ttbi.lua, except that each wheel follows the rail top under it:
--   r_wky = (u_R + u_L) / 2,  theta_wkx = (u_L - u_R) / (2 b),
--   u_s = w_r,s(x_k, t) + zeta_s(x_k)   (zeta_R, zeta_L: inputs, zero when not given),
-- substituted into the wheelsets' energies (ttb.contact), so the wheelsets
-- keep only r_wkz: 48 coordinates (16 train + 32 track and bridge), 96 states.
-- The wheelset masses ride on the rails, so the mass matrix is time-dependent
-- (a constant part plus one rank-one term per wheelset motion). Contact forces
-- come from the wheelsets' equations of motion. With x_k = v t - offset, the
-- constrained motions' rates bring the profile's slope and curvature (the
-- paper's eqs. 11-13): d/dt zeta_s(x_k) = v zeta_s'(x_k), d2/dt2 = v^2 zeta_s''(x_k),
-- so a profile must be smooth to its second derivative (the runtime's
-- cubic splines are C2).
local ttbi = require "ttb.ttbi.system"
local contact = require "ttb.contact"

local p = ttbi.parameters()

ttbi.assemble(p, function(rails)
  return contact.rigid { rails = rails, k_Hz = p.k_Hz, b = p.b, g = p.g,
                        zeta = ttbi.irregularity() }
end)
