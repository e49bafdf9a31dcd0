-- A chain of N equal masses m, the first tied to the ground, each to the
-- next, by springs k (fixed-free): its structural argument N sets how many.
-- Closed form of its natural frequencies (tests/commands/args.sh):
--   omega_j = 2 sqrt(k/m) sin((2j - 1) pi / (2 (2N + 1))),  j = 1 .. N
local N = arg("N", 2, "masses in the chain")
local p = params {
  m = { 1, "kg", "each mass" },
  k = { 100, "N/m", "each spring" },
}
local q = {}
for j = 1, N do q[j] = coord("x" .. j, "m", "displacement of mass " .. j) end
for j = 1, N do
  kinetic(0.5 * p.m * dot(q[j])^2)
  potential(0.5 * p.k * (q[j] - (j > 1 and q[j - 1] or 0))^2)
end
output("x_last", q[N], "m")
duration(1)
