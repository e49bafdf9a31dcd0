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
-- Rayleigh damping from two frequencies and a ratio (ttb.rayleigh): for
-- f_1, f_2 [Hz] and zeta, with w_i = 2 pi f_i,  a = 2 zeta w_1 w_2 / (w_1 + w_2),
-- b = 2 zeta / (w_1 + w_2): a damping ratio zeta at both frequencies.
--
-- The track's :w(x), :slope(x), :velocity(x) read the rail at a point x(t)
-- (a wheel: a function of time); :deck(j):w(x) reads deck j. Off a line
-- the deflection is zero. A load or a spring on :w(x) puts its force on the
-- element under x through the shape functions, found at run time.
--
-- fe.beam(opts): a beam of Hermite elements (a bridge) over [from, to] on
-- pinned supports at both ends and at inner[], `elements` per span.
local rayleigh = require "ttb.rayleigh"

local fe = {}

local Line = {}
Line.__index = Line

function Line:w(x) return field(self.sub, self.line, 0, x) end
function Line:slope(x) return field(self.sub, self.line, 1, x) end
function Line:curvature(x) return field(self.sub, self.line, 2, x) end
function Line:velocity(x) return dot(self:w(x)) end

local function line(sub, l) return setmetatable({ sub = sub, line = l }, Line) end

-- The Rayleigh coefficients a, b of d = { a = .., b = .. } or
-- d = { f1 = .., f2 = .., zeta = .. } (ttb.rayleigh); none: 0, 0.
function fe.rayleigh(d, what) return rayleigh.coefficients(d, what or "fe_track") end

local function need(t, key, what)
  if t == nil or t[key] == nil then fail("fe_track: " .. what .. " needs " .. key) end
  return t[key]
end

-- A deck's properties from t = { EI, mu, damping, k, c } (`what` names it).
local function deck_props(t, what)
  local a, b = fe.rayleigh(t.damping, "fe_track: " .. what)
  return { EI = need(t, "EI", what), mu = need(t, "mu", what), a = a, b = b, k_d = t.k, c_d = t.c }
end

-- The substructure table of a track of kind `kind` ("track", "track2"): its
-- layout and the properties of rail, pads, sleepers, ballast and subgrade,
-- the decks' properties given (one table a deck line).
local function track_table(opts, kind, decks_props)
  local rail, pad = need(opts, "rail", "the track"), need(opts, "pad", "the track")
  local sleeper, ballast = need(opts, "sleeper", "the track"), need(opts, "ballast", "the track")
  local subgrade = opts.subgrade or {}
  local ra, rb = fe.rayleigh(rail.damping, "fe_track: the rail")
  local decks = {}
  for j, br in ipairs(opts.bridges or {}) do
    decks[j] = { from = br.from, to = br.to, inner = br.inner, layout = br.layout }
  end
  return {
    name = opts.name, kind = kind, x_a = opts.from, x_b = opts.to, l_s = opts.l_s,
    sleeper_offset = opts.sleeper_offset or opts.l_s / 2, rail_per_bay = opts.rail_per_bay,
    ends = opts.ends, decks = decks,
    props = { g = opts.g, EI = need(rail, "EI", "the rail"), mu = need(rail, "mu", "the rail"),
              a = ra, b = rb, k_p = need(pad, "k", "the pad"), c_p = pad.c,
              m_s = need(sleeper, "m", "the sleeper"), k_b = need(ballast, "k", "the ballast"),
              c_b = ballast.c, m_b = ballast.m, k_f = subgrade.k, c_f = subgrade.c,
              k_w = ballast.k_w, c_w = ballast.c_w, deck = decks_props },
  }
end

-- opts: name, from, to, l_s, sleeper_offset (l_s / 2), rail_per_bay (2),
--   ends ("free" | "pinned" | "fixed"), g (0: no weight),
--   rail = { EI, mu, damping = { f1, f2, zeta } or { a, b } },
--   pad = { k, c }, sleeper = { m }, ballast = { m, k, c, k_w, c_w },
--   subgrade = { k, c },
--   bridges = { { from, to, inner = { .. }, layout = "bed" | "spring" | "lumped",
--                 EI, mu, damping, k, c (ballast to deck: "bed") }, ... }.
function fe.track(opts)
  local props = {}
  for j, br in ipairs(opts.bridges or {}) do props[j] = deck_props(br, "bridge " .. j) end
  local s = substructure(track_table(opts, "track", props))
  local track = line(s, 0)
  track.decks = {}
  for j = 1, #(opts.bridges or {}) do track.decks[j] = line(s, j) end
  function track:deck(j) return self.decks[j] end
  return track
end

-- fe.track3d(opts): a 3D track (kind "track2"): two rails, right (s = 1) at
-- the lateral offset +b_r and left (s = -1) at -b_r, each its own line of
-- Hermite elements as fe.track's rail, on sleepers rigid in roll (vertical
-- w_s, mass sleeper.m, the whole sleeper's; roll phi_s, inertia sleeper.I;
-- the sleeper's w at the lateral offset y is w_s + y phi_s). Rail s's pad
-- (per rail seat) joins its node to w_s + s b_r phi_s; under each sleeper
-- end s, at w_s + s b_b phi_s (b_b default b_r), that side's ballast spring,
-- ballast mass, subgrade and shear springs as fe.track's (per sleeper end).
-- A bridge has two deck lines, one under each rail, each with its own
-- properties: the bridge's EI, mu, damping, k, c, or per side in
-- right = { ... }, left = { ... } (e.g. left = { EI = .. }). Loaded alike on
-- both rails it is two fe.track's, each with half the sleeper's mass.
-- track:rail(s) (s = 1 right, -1 left) has :w(x), :slope(x), :velocity(x);
-- track:deck(j, s) deck j's line under rail s. Lines: 0 right rail, 1 left
-- rail, 2 + 2 (j - 1) deck j right, 3 + 2 (j - 1) deck j left. At most 4
-- bridges.
-- opts: fe.track's, and b_r, b_b, sleeper = { m, I }.
function fe.track3d(opts)
  local props = {}
  for j, br in ipairs(opts.bridges or {}) do
    for i, side in ipairs { "right", "left" } do
      local own, t = br[side] or {}, {}
      for _, key in ipairs { "EI", "mu", "damping", "k", "c" } do
        if own[key] ~= nil then t[key] = own[key] else t[key] = br[key] end
      end
      props[2 * (j - 1) + i] = deck_props(t, "bridge " .. j .. " (" .. side .. ")")
    end
  end
  local spec = track_table(opts, "track2", props)
  spec.b_r, spec.b_b = need(opts, "b_r", "the track"), opts.b_b
  spec.props.I_s = need(need(opts, "sleeper", "the track"), "I", "the sleeper")
  local s = substructure(spec)
  local track = { rails = { [1] = line(s, 0), [-1] = line(s, 1) }, decks = {} }
  for j = 1, #(opts.bridges or {}) do
    track.decks[j] = { [1] = line(s, 2 + 2 * (j - 1)), [-1] = line(s, 3 + 2 * (j - 1)) }
  end
  local function side(sd)
    if sd ~= 1 and sd ~= -1 then fail("fe_track: a side is 1 (right) or -1 (left)") end
    return sd
  end
  function track:rail(sd) return self.rails[side(sd)] end
  function track:deck(j, sd)
    if not self.decks[j] then fail("fe_track: no deck " .. tostring(j)) end
    return self.decks[j][side(sd)]
  end
  return track
end

-- opts: name, from, to, elements (per span), inner = { .. } (inner supports),
--   EI, mu, damping = { f1, f2, zeta } or { a, b }, g.
function fe.beam(opts)
  local a, b = fe.rayleigh(opts.damping, "fe_track: beam " .. tostring(opts.name))
  local s = substructure {
    name = opts.name, kind = "beam", x_a = opts.from, x_b = opts.to,
    elements = opts.elements, inner = opts.inner,
    props = { g = opts.g, EI = opts.EI, mu = opts.mu, a = a, b = b },
  }
  return line(s, 0)
end

return fe
