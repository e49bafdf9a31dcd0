-- One rail line of a ballasted track that runs on over the embankment before
-- and after the bridge (docs/bridges.md "Approach track").
--
-- Three layers over the whole line x_a <= x <= x_b, from the top: rail w_r
-- (Euler-Bernoulli, E_r I_r, mu_r), sleeper layer w_s and ballast layer w_ba
-- (smeared, rho = m / l_s, no bending), each in the same n sine modes of the
-- line, L_t = x_b - x_a (ttb.beam on [0, L_t], shifted):
--   w(x, t) = sum_i phi_i(x - x_a) q_i(t),   phi_i(u) = sqrt(2/L_t) sin(i pi u / L_t),
-- so the rail is continuous over the abutments and pinned only at the line's
-- far ends. Pads and ballast couple the layers mode by mode, as in the paper's
-- track (ttb.track): V += 1/2 sum_i [k_p' (q_i - gamma_i)^2 + k_b' (gamma_i - psi_i)^2],
-- k' = k / l_s per length, dampers alike. The rail's own damping: c per
-- length (D += 1/2 c sum_i q_i'^2) and rail.rayleigh (C = a M + b K of the
-- rail alone, ttb.beam's rayleigh). Below the ballast the support
-- varies along the line: segments [a, b] with their own stiffness and damping
-- per rail seat, on the ground (the subgrade of the embankment) or on a bridge
-- line under = an object with :w(x) (ttb.beam's simply supported beam, a
-- ttb.modal_bridge line):
--   V += 1/2 int_a^b k' (w_ba(x) - w_under(x))^2 dx
--      = 1/2 k' sum_ij I_ij psi_i psi_j - k' int_a^b w_ba w_under dx + 1/2 k' int_a^b w_under^2 dx,
-- D alike with c'. The ballast's own part in closed form, with u = x - x_a,
-- k_i = i pi / L_t, d = k_i - k_j, s = k_i + k_j:
--   I_ij = int phi_i phi_j dx = 1/L_t [sin(d u)/d - sin(s u)/s] from u(a) to u(b)  (i /= j),
--   I_ii = 1/L_t [u - sin(2 k_i u)/(2 k_i)] from u(a) to u(b)
-- (parameter expressions, computed once per run: over the whole line I_ij
-- = delta_ij); the parts with the bridge by Gauss-Legendre quadrature in the
-- segment (ttb.quadrature), sum_q W_q k' (...)(x_q), which needs no closed
-- form for any pair of shapes and lets the ends be parameters (an approach
-- length set at run time). The number of points of a segment of length l
-- defaults to ceil(K l / 3) + 8 at the parameter defaults, K = n pi / L_t +
-- 2 m pi / l, m the bridge's modes: the highest wave number of a product of
-- two shapes; a segment's `points` overrides it.
-- Built, the line adds all its energies.
local beam = require "ttb.beam"
local quadrature = require "ttb.quadrature"

local Line = {}
Line.__index = Line

local approach = {}

local function couple(k, c, upper, lower)
  for i = 1, upper.modes do spring(k, c, upper.q[i] - lower.q[i]) end
end

local function default_points(seg, n, L_t, m)
  local l, Lt = value(seg.to - seg.from), value(L_t)
  if not (l and Lt and l > 0 and Lt > 0) then
    fail("approach track: segment ends and line must have positive lengths at the defaults")
  end
  local K = n * math.pi / Lt + 2 * (m or 0) * math.pi / l
  return math.ceil(K * l / 3) + 8
end

-- 1/2 int_a^b k' w_ba^2 dx and the same with c' for dissipation, in closed
-- form over the ballast modes of the line.
local function ballast_bed(line, a, b, k, c)
  local n, L_t, q = line.ballast.modes, line.x_b - line.x_a, line.ballast.q
  local u0, u1 = a - line.x_a, b - line.x_a
  local V, D = 0, 0
  for i = 1, n do
    for j = i, n do
      local I
      if i == j then
        local k2 = 2 * i * pi / L_t
        I = (u1 - u0 - (sin(k2 * u1) - sin(k2 * u0)) / k2) / L_t
      else
        local d, s = (i - j) * pi / L_t, (i + j) * pi / L_t
        I = ((sin(d * u1) - sin(d * u0)) / d - (sin(s * u1) - sin(s * u0)) / s) / L_t
      end
      local f = i == j and 1 / 2 or 1
      V = V + f * k * I * q[i] * q[j]
      if c ~= 0 then D = D + f * c * I * dot(q[i]) * dot(q[j]) end
    end
  end
  potential(V)
  if c ~= 0 then dissipation(D) end
end

-- opts: name (suffix of the coordinate names), x_a, x_b (ends of the line),
--   modes, l_s, rail = { EI, mu, c, rayleigh = { f1, f2, zeta } or { a, b } },
--   sleeper = { m }, ballast = { m },
--   rail_sleeper, sleeper_ballast = { k, c } per rail seat,
--   supports = { { from, to, k, c, under = nil | line with :w(x), modes = number
--                  of modes of under (for the default points), points = n }, ... }.
function approach.layered(opts)
  local line = setmetatable({}, Line)
  local n, l_s = opts.modes or 16, opts.l_s
  require_nonnegative(l_s, "sleeper spacing l_s")
  line.x_a, line.x_b = opts.x_a, opts.x_b
  local L_t = opts.x_b - opts.x_a
  local function layer(what, EI, mu, damping)
    local b = beam.simply_supported { name = what .. "_" .. opts.name, L = L_t, EI = EI,
                                      mu = mu, modes = n, rayleigh = damping }
    include(b)
    return b
  end
  line.rail = layer("rail", opts.rail.EI, opts.rail.mu, opts.rail.rayleigh)
  line.sleeper = layer("sleeper", 0, opts.sleeper.m / l_s)
  line.ballast = layer("ballast", 0, opts.ballast.m / l_s)
  if opts.rail.c and opts.rail.c ~= 0 then
    for i = 1, n do spring(0, opts.rail.c, line.rail.q[i]) end
  end
  couple(opts.rail_sleeper.k / l_s, opts.rail_sleeper.c / l_s, line.rail, line.sleeper)
  couple(opts.sleeper_ballast.k / l_s, opts.sleeper_ballast.c / l_s, line.sleeper, line.ballast)
  line.points = 0
  for _, seg in ipairs(opts.supports) do
    local k, c = seg.k / l_s, (seg.c or 0) / l_s
    require_nonnegative(k, "support stiffness")
    require_nonnegative(c, "support damping")
    ballast_bed(line, seg.from, seg.to, k, c)
    if seg.under then
      local np = seg.points or default_points(seg, n, L_t, seg.modes)
      for _, pt in ipairs(quadrature.points(seg.from, seg.to, np)) do
        local wb, wu = line:ballast_w(pt.x), seg.under:w(pt.x)
        potential(pt.W * k * (wu ^ 2 / 2 - wb * wu))
        if c ~= 0 then dissipation(pt.W * c * (dot(wu) ^ 2 / 2 - dot(wb) * dot(wu))) end
      end
      line.points = line.points + np
    end
  end
  return line
end

function Line:ballast_w(x) return self.ballast:w(x - self.x_a) end
function Line:rail_w(x) return self.rail:w(x - self.x_a) end      -- zero beyond the line's ends
function Line:w(x) return self:rail_w(x) end                       -- for ttb.contact: the rail
function Line:rail_velocity(x) return dot(self:rail_w(x)) end

return approach
