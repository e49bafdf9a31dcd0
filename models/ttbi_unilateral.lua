-- Train-track-bridge interaction in a magnetic field, nonlinear unilateral
-- Hertz contact (docs/model.md, docs/bridges.md "Unilateral contact").
--
-- As models/ttbi.lua (the paper's system: 56 coordinates, 112 states), except
-- the wheel-rail contact: instead of the paper's linearised bilateral spring
-- k_H, each wheel presses on its rail with Hertz's law
--   P = C_H delta^(3/2) for delta > 0,   P = 0 for delta <= 0,
--   delta = u_s - (r_wky - s b theta_wkx),  u_s = w_r,s(x_k, t) + zeta_s(x_k),
-- from V = 2/5 C_H max(delta, 0)^(5/2) (ttb.contact unilateral): no tension,
-- and a wheel that lifts off flies until it meets the rail again. C_H is set
-- so that the tangent stiffness at the static wheel load Q0 = g M / 8 =
-- 78.48 kN is the paper's k_H = 1.3e9 N/m:
--   3/2 C_H^(2/3) Q0^(1/3) = k_H  =>  C_H = (k_H / (3/2 Q0^(1/3)))^(3/2) = 9.1075e10 N/m^1.5,
-- so that small motions about the static state are the paper's. The
-- wheelsets' coordinates count from where they rest under Q0 on undeformed
-- rails (delta_0 = (Q0 / C_H)^(2/3) = 0.090 mm, ttb.contact).
-- The compressions delta_kS are event outputs: the integrators locate their
-- zero crossings, and ttb run lists every loss of contact per wheel with its
-- moment and duration (out/ttbi_unilateral_events.csv).
local ttbi = require "ttb.ttbi.system"

local p = ttbi.parameters()
ttbi.assemble(p, ttbi.unilateral_contact(p))
