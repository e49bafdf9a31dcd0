-- An integral that vanishes analytically, int_0^L sin(pi x / L) sin(3 pi x / L) dx
-- = 0, in the closed form a block writes (ttb.approach_track's ballast bed), its
-- ends computed in doubles (0.1 + 0.2 is not 0.3): evaluated, it is 2.3e-20, a
-- coupling of q1 and q2 that is only rounding. The generator drops it:
-- dF/dx has 4 entries (the two velocities, the two diagonal springs), not 6.
local a, b = 0, 0.3
local L = b - a
local p = params { k = { 1e7, "N/m" }, m = { 100, "kg" } }
local q1, q2 = coord("q1", "m"), coord("q2", "m")
kinetic(p.m * (dot(q1) ^ 2 + dot(q2) ^ 2) / 2)
local d, s = pi / L, 3 * pi / L
local u0, u1 = 0, 0.1 + 0.2
local I = ((sin(d * u1) - sin(d * u0)) / d - (sin(s * u1) - sin(s * u0)) / s) / L
potential(p.k * (q1 ^ 2 + q2 ^ 2) / 2 + p.k * I * q1 * q2)
output("q1", q1, "m")
