-- Simply supported Euler–Bernoulli beam in n normalised sine modes (the paper's C.22).
--
--   w(x, t) = sum_i phi_i(x) q_i(t),   phi_i(x) = sqrt(2/L) sin(i pi x / L),  0 <= x <= L
--   int_0^L phi_i phi_j dx = delta_ij, int_0^L phi_i'' phi_j'' dx = (i pi / L)^4 delta_ij,
--   int_0^L phi_i' phi_j' dx = (i pi / L)^2 delta_ij, so
--   T = 1/2 mu sum qi'^2
--   V = 1/2 sum [EI (i pi/L)^4 + N (i pi/L)^2] qi^2      (N: axial tension or magnetic kappa_m)
--   D = 1/2 c sum qi'^2                                   (c: viscous damping per length)
--       + 1/2 sum 2 zeta mu omega_i qi'^2                 (zeta: a damping ratio in every mode,
--                                                          as EN 1991-2 gives it)
--       + 1/2 sum (a mu + b (EI (i pi/L)^4 + N (i pi/L)^2)) qi'^2
--                                                         (rayleigh: C = a M + b K, ttb.rayleigh)
--   so mode i has the damping ratio zeta + c / (2 mu omega_i) + a / (2 omega_i) + b omega_i / 2,
--   omega_i its bare frequency.
-- w, slope and velocity at a moving point x(t) are zero off the span (span window).
local rayleigh = require "ttb.rayleigh"

local M = {}
M.__index = M

local beam = {}

-- opts: name, L, EI, mu, modes (default 4), c (default 0), zeta (default 0), N (default 0),
--   rayleigh = { f1, f2, zeta } or { a, b } (default none)
function beam.simply_supported(opts)
  local b = setmetatable({}, M)
  b.name = assert(opts.name, "beam: name is required")
  b.L, b.EI, b.mu = opts.L, opts.EI, opts.mu
  b.modes = opts.modes or 4
  b.c, b.N, b.zeta = opts.c or 0, opts.N or 0, opts.zeta or 0
  require_parameter(b.L, "beam length L")
  require_nonnegative(b.EI, "beam bending stiffness EI")
  require_nonnegative(b.mu, "beam mass per length mu")
  require_nonnegative(b.c, "beam damping c")
  require_nonnegative(b.zeta, "beam damping ratio zeta")
  require_parameter(b.N, "beam axial tension N")
  b.q = {}
  b.T, b.V, b.D = 0, 0, 0
  for i = 1, b.modes do
    local qi = coord(b.name .. "_q" .. i, "m^1.5", "modal coordinate " .. i .. " of " .. b.name ..
                     ": w(x) = sum q_i sqrt(2/L) sin(i pi x/L), so m^1.5 = m sqrt(m)")
    b.q[i] = qi
    b.T = b.T + b.mu * dot(qi) ^ 2 / 2
    b.V = b.V + b:stiffness(i) * qi ^ 2 / 2
    b.D = b.D + b.c * dot(qi) ^ 2 / 2
  end
  if b.zeta ~= 0 then
    for i = 1, b.modes do b.D = b.D + b.zeta * b.mu * b:omega(i) * dot(b.q[i]) ^ 2 end
  end
  if opts.rayleigh ~= nil then
    local ra, rb = rayleigh.coefficients(opts.rayleigh, "beam " .. b.name)
    for i = 1, b.modes do
      b.D = b.D + rayleigh.modal(ra, rb, b.mu, b:stiffness(i)) * dot(b.q[i]) ^ 2 / 2
    end
  end
  return b
end

-- Mode shape i and its x-derivatives (order 0, 1, 2) at x, zero off the span.
function M:shape(i, x, order)
  local k = i * pi / self.L
  local a = sqrt(2 / self.L) * span(x, 0, self.L)
  if order == 0 then return a * sin(k * x) end
  if order == 1 then return a * k * cos(k * x) end
  return -a * k ^ 2 * sin(k * x)
end

function M:modal_sum(x, order)
  local s = 0
  for i = 1, self.modes do s = s + self:shape(i, x, order) * self.q[i] end
  return s
end

function M:w(x) return self:modal_sum(x, 0) end           -- deflection
function M:slope(x) return self:modal_sum(x, 1) end       -- dw/dx
function M:curvature(x) return self:modal_sum(x, 2) end   -- d2w/dx2
function M:velocity(x) return dot(self:w(x)) end          -- total dw/dt at x(t)

-- The modal stiffness of mode i (its modal mass is mu), a parameter expression.
function M:stiffness(i)
  local k = i * pi / self.L
  return self.EI * k ^ 4 + self.N * k ^ 2
end

-- The natural circular frequency of mode i (bare beam), a parameter expression.
function M:omega(i) return sqrt(self:stiffness(i) / self.mu) end

return beam
