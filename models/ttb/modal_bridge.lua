-- A bridge given by its modes (docs/bridges.md "Bridges from modes"): from a
-- finite-element program, or computed by ttb (ttb bridge-modes) for a
-- continuous beam over several spans or any supports.
--
-- n modes j with natural frequency f_j, modal mass m_j and damping ratio
-- zeta_j (parameters <name>_f<j>, <name>_m<j>, <name>_zeta<j>), and shape
-- phi_s,j(x) along each rail line s (an input, <name>_<s>_phi<j>, a table
-- attached at run time: ttb run --modes <name>=MODES.csv,SHAPES.csv):
--   w_s(x, t) = sum_j phi_s,j(x) beta_j(t),
--   T = 1/2 sum_j m_j beta_j'^2,  V = 1/2 sum_j m_j omega_j^2 beta_j^2,
--   D = 1/2 sum_j 2 zeta_j m_j omega_j beta_j'^2,   omega_j = 2 pi f_j,
-- and with opts.rayleigh (C = a M + b K, ttb.rayleigh) also
--   D += 1/2 sum_j (a m_j + b m_j omega_j^2) beta_j'^2,
-- a damping ratio a / (2 omega_j) + b omega_j / 2 added to zeta_j;
-- so that a force F at x on line s drives mode j by F phi_s,j(x): with the
-- mass-normalised shapes of a finite-element program, m_j = 1. The shapes'
-- unit is 1 (any normalisation; m_j must match it). A mode whose shapes are
-- not attached is zero on every line and carries nothing (a bridge with no
-- file is rigid).
local rayleigh = require "ttb.rayleigh"

local M = {}
M.__index = M

local Line = {}
Line.__index = Line

local modal = {}

-- opts: name, modes, lines = { "R", "L", ... }, defaults = { f = , m = , zeta = }
-- (the parameters' default values, every mode alike), rayleigh = { f1, f2, zeta }
-- or { a, b } (default none).
function modal.bridge(opts)
  local b = setmetatable({ name = opts.name, modes = opts.modes, q = {}, lines = {} }, M)
  local d = opts.defaults or {}
  local spec = {}
  for j = 1, b.modes do
    spec[b.name .. "_f" .. j] = { d.f or 1, "Hz", "natural frequency of bridge mode " .. j }
    spec[b.name .. "_m" .. j] = { d.m or 1, "kg", "modal mass of bridge mode " .. j }
    spec[b.name .. "_zeta" .. j] = { d.zeta or 0.02, "1", "damping ratio of bridge mode " .. j }
  end
  local p = params(spec)
  b.f, b.m, b.zeta = {}, {}, {}
  b.T, b.V, b.D = 0, 0, 0
  for j = 1, b.modes do
    local f, m, z = p[b.name .. "_f" .. j], p[b.name .. "_m" .. j], p[b.name .. "_zeta" .. j]
    require_nonnegative(m, "modal mass of mode " .. j)
    local beta = coord(b.name .. "_b" .. j, "m", "coordinate of bridge mode " .. j ..
                       ": w_s(x) = sum_j phi_s,j(x) beta_j, the shapes in 1")
    local omega = 2 * pi * f
    b.q[j], b.f[j], b.m[j], b.zeta[j] = beta, f, m, z
    b.T = b.T + m * dot(beta) ^ 2 / 2
    b.V = b.V + m * omega ^ 2 * beta ^ 2 / 2
    b.D = b.D + z * m * omega * dot(beta) ^ 2
  end
  if opts.rayleigh ~= nil then
    local ra, rb = rayleigh.coefficients(opts.rayleigh, "modal bridge " .. b.name)
    for j = 1, b.modes do
      local omega = 2 * pi * b.f[j]
      b.D = b.D + rayleigh.modal(ra, rb, b.m[j], b.m[j] * omega ^ 2) * dot(b.q[j]) ^ 2 / 2
    end
  end
  for _, s in ipairs(opts.lines) do
    local line = setmetatable({ bridge = b, phi = {} }, Line)
    for j = 1, b.modes do
      line.phi[j] = input(b.name .. "_" .. s .. "_phi" .. j, "1",
                          "shape of bridge mode " .. j .. " along rail line " .. s)
    end
    b.lines[s] = line
  end
  return b
end

function M:line(s) return self.lines[s] end

-- Deflection of line s at x: sum_j phi_j(x) beta_j.
function Line:w(x)
  local w = 0
  for j = 1, self.bridge.modes do w = w + self.phi[j](x) * self.bridge.q[j] end
  return w
end

return modal
