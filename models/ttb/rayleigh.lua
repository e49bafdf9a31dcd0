-- Rayleigh damping, C = a M + b K, the one formula of every block that takes
-- it (ttb.beam, ttb.modal_bridge, ttb.approach_track's rail, ttb.fe_track).
--
-- In an undamped mode phi of circular frequency omega (K phi = omega^2 M phi)
-- with modal mass m = phi^T M phi and modal stiffness k = m omega^2, C gives
-- the modal damping c = a m + b k, so the mode's damping ratio is
--   zeta(omega) = c / (2 m omega) = a / (2 omega) + b omega / 2.
-- From two frequencies f1, f2 [Hz] and a ratio zeta, with w_i = 2 pi f_i,
--   a = 2 zeta w1 w2 / (w1 + w2),   b = 2 zeta / (w1 + w2)
-- give zeta(w1) = zeta(w2) = zeta (below zeta between them, above outside).
-- The description is d = { f1 = .., f2 = .., zeta = .. } or d = { a = .., b = .. }
-- (a in 1/s, b in s), each a parameter expression, checked at the defaults.
local rayleigh = {}

local forms = { f1 = "f", f2 = "f", zeta = "f", a = "ab", b = "ab" }

local function positive(x, what)
  require_parameter(x, what)
  local v = value(x)
  if v ~= nil and not (v > 0) then fail(string.format("%s must be positive, got %g", what, v)) end
end

-- The coefficients a, b of description d (nil: 0, 0); `what` names the block
-- in messages.
function rayleigh.coefficients(d, what)
  if d == nil then return 0, 0 end
  if type(d) ~= "table" then fail(what .. ": rayleigh damping is a table { f1, f2, zeta } or { a, b }") end
  local form
  for key in pairs(d) do
    local f = forms[key]
    if not f then fail(what .. ": rayleigh damping has no key '" .. tostring(key) .. "' (f1, f2, zeta or a, b)") end
    if form and form ~= f then fail(what .. ": rayleigh damping is { f1, f2, zeta } or { a, b }, not both") end
    form = f
  end
  if form == "f" then
    for _, key in ipairs { "f1", "f2", "zeta" } do
      if d[key] == nil then fail(what .. ": rayleigh damping { f1, f2, zeta } needs " .. key) end
    end
    positive(d.f1, what .. ": rayleigh frequency f1")
    positive(d.f2, what .. ": rayleigh frequency f2")
    require_nonnegative(d.zeta, what .. ": rayleigh damping ratio zeta")
    local w1, w2 = 2 * pi * d.f1, 2 * pi * d.f2
    return 2 * d.zeta * w1 * w2 / (w1 + w2), 2 * d.zeta / (w1 + w2)
  end
  local a, b = d.a or 0, d.b or 0
  require_nonnegative(a, what .. ": rayleigh coefficient a")
  require_nonnegative(b, what .. ": rayleigh coefficient b")
  return a, b
end

-- The modal damping coefficient a m + b k of a mode of modal mass m and
-- modal stiffness k.
function rayleigh.modal(a, b, m, k) return a * m + b * k end

return rayleigh
