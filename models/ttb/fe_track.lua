-- Finite-element track and bridge substructures (docs/substructures.md).
--
-- Both are linear substructures held as sparse data (ttb_substructure.h):
-- their matrices are assembled at run time from the parameters, and the
-- generated code holds only what couples to them, so a longer track or finer
-- elements cost no generation time.
--
-- fe.track(opts): one rail line over [from, to] in Hermite Euler-Bernoulli
-- elements (rail_per_bay per sleeper bay), a sleeper (point mass) on a rail
-- pad under the rail node at every sleeper, a ballast mass under each sleeper
-- on the subgrade and tied to its neighbours by shear springs (Zhai's
-- ballast), and over each bridge deck the sleepers on the deck as its layout
-- says ("bed": sleeper - ballast spring - ballast mass - deck spring - deck;
-- "spring": sleeper - ballast spring - deck; "lumped": the same with the
-- ballast mass lumped on the deck node), the deck its own line of Hermite
-- elements pinned at its supports. Per rail seat (one rail of the track):
--   M u'' + C u' + K u = f_g + sum_k N(x_k) F_k,
-- M lumped, C = a M + b K (Rayleigh) per component plus the discrete dampers.
-- Rayleigh damping from two frequencies and a ratio: for f_1, f_2 [Hz] and
-- zeta, with w_i = 2 pi f_i,  a = 2 zeta w_1 w_2 / (w_1 + w_2),
-- b = 2 zeta / (w_1 + w_2): a damping ratio zeta at both frequencies.
--
-- The track's :w(x), :slope(x), :velocity(x) read the rail at a point x(t)
-- (a wheel: a function of time); :deck(j):w(x) reads deck j. Off a line
-- the deflection is zero. A load or a spring on :w(x) puts its force on the
-- element under x through the shape functions, found at run time.
--
-- fe.beam(opts): a beam of Hermite elements (a bridge) over [from, to] on
-- pinned supports at both ends and at inner[], `elements` per span.
local fe = {}

local Line = {}
Line.__index = Line

function Line:w(x) return field(self.sub, self.line, 0, x) end
function Line:slope(x) return field(self.sub, self.line, 1, x) end
function Line:curvature(x) return field(self.sub, self.line, 2, x) end
function Line:velocity(x) return dot(self:w(x)) end

local function line(sub, l) return setmetatable({ sub = sub, line = l }, Line) end

-- The Rayleigh coefficients a, b of d = { a = .., b = .. } or
-- d = { f1 = .., f2 = .., zeta = .. }; none: 0, 0.
function fe.rayleigh(d)
  if not d then return 0, 0 end
  if d.zeta then
    local w1, w2 = 2 * pi * d.f1, 2 * pi * d.f2
    return 2 * d.zeta * w1 * w2 / (w1 + w2), 2 * d.zeta / (w1 + w2)
  end
  return d.a or 0, d.b or 0
end

local function need(t, key, what)
  if t == nil or t[key] == nil then fail("fe_track: " .. what .. " needs " .. key) end
  return t[key]
end

-- opts: name, from, to, l_s, sleeper_offset (l_s / 2), rail_per_bay (2),
--   ends ("free" | "pinned" | "fixed"), g (0: no weight),
--   rail = { EI, mu, damping = { f1, f2, zeta } or { a, b } },
--   pad = { k, c }, sleeper = { m }, ballast = { m, k, c, k_w, c_w },
--   subgrade = { k, c },
--   bridges = { { from, to, inner = { .. }, layout = "bed" | "spring" | "lumped",
--                 EI, mu, damping, k, c (ballast to deck: "bed") }, ... }.
function fe.track(opts)
  local rail, pad = need(opts, "rail", "the track"), need(opts, "pad", "the track")
  local sleeper, ballast = need(opts, "sleeper", "the track"), need(opts, "ballast", "the track")
  local subgrade = opts.subgrade or {}
  local ra, rb = fe.rayleigh(rail.damping)
  local decks, deck_props = {}, {}
  for j, br in ipairs(opts.bridges or {}) do
    decks[j] = { from = br.from, to = br.to, inner = br.inner, layout = br.layout }
    local a, b = fe.rayleigh(br.damping)
    deck_props[j] = { EI = need(br, "EI", "bridge " .. j), mu = need(br, "mu", "bridge " .. j),
                      a = a, b = b, k_d = br.k, c_d = br.c }
  end
  local s = substructure {
    name = opts.name, kind = "track", x_a = opts.from, x_b = opts.to, l_s = opts.l_s,
    sleeper_offset = opts.sleeper_offset or opts.l_s / 2, rail_per_bay = opts.rail_per_bay,
    ends = opts.ends, decks = decks,
    props = { g = opts.g, EI = need(rail, "EI", "the rail"), mu = need(rail, "mu", "the rail"),
              a = ra, b = rb, k_p = need(pad, "k", "the pad"), c_p = pad.c,
              m_s = need(sleeper, "m", "the sleeper"), k_b = need(ballast, "k", "the ballast"),
              c_b = ballast.c, m_b = ballast.m, k_f = subgrade.k, c_f = subgrade.c,
              k_w = ballast.k_w, c_w = ballast.c_w, deck = deck_props },
  }
  local track = line(s, 0)
  track.decks = {}
  for j = 1, #decks do track.decks[j] = line(s, j) end
  function track:deck(j) return self.decks[j] end
  return track
end

-- opts: name, from, to, elements (per span), inner = { .. } (inner supports),
--   EI, mu, damping = { f1, f2, zeta } or { a, b }, g.
function fe.beam(opts)
  local a, b = fe.rayleigh(opts.damping)
  local s = substructure {
    name = opts.name, kind = "beam", x_a = opts.from, x_b = opts.to,
    elements = opts.elements, inner = opts.inner,
    props = { g = opts.g, EI = opts.EI, mu = opts.mu, a = a, b = b },
  }
  return line(s, 0)
end

return fe
