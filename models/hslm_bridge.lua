-- A simply supported bridge span crossed by the EN 1991-2 HSLM-A trains as
-- moving axle loads (docs/check.md): the model `ttb check` runs, and one that a
-- sweep over trains and speeds needs no regeneration for:
--   ttb sweep hslm_bridge --vary v=40:120:0.5 --vary train=1:10:1
--
-- The span: ttb.en1991.hslm_span (modal coordinates q_1 .. q_5 of the deck, modes
-- switched on by the parameter modes, damping ratio zeta in every mode).
-- Train: parameter train = j selects HSLM-A<j> (ttb.en1991.hslm): axle k of slot
-- k = 1 .. 50 has position x_k = sum_j [train = j] x_kj and force
-- P_k = sum_j [train = j] P_j (0 where HSLM-A<j> has fewer axles), the
-- selection [train = j] = span(train, j - 1/2, j + 1/2) a parameter-only
-- factor, computed once per parameter set. The forces act on the modes in use
-- (ttb.axle_loads):
--   Q_i = - on_i sum_k P_k span(v t - x_k, 0, L) phi_i(v t - x_k).
-- Outputs (ttb.en1991.hslm_span): deflection and acceleration at midspan and the
-- quarter points (downward deflection is negative).
local hslm_span = require "ttb.en1991.hslm_span"
local axle_loads = require "ttb.axle_loads"
local hslm = require "ttb.en1991.hslm"

local s = hslm_span.new()
local p = s.p
local pt = params {
  train = { 1,       "1",     "HSLM-A train (1 to 10)" },
}

local function of_train(values)
  local e = 0
  for j, value in ipairs(values) do e = e + span(pt.train, j - 0.5, j + 0.5) * value end
  return e
end

local positions = {}
for j, tr in ipairs(hslm.trains) do positions[j] = hslm.positions(tr) end
local axles = {}
for k = 1, hslm.max_axles do
  local x, P = {}, {}
  for j, tr in ipairs(hslm.trains) do
    x[j] = positions[j][k] or 0
    P[j] = positions[j][k] and tr.P or 0
  end
  axles[k] = { x = of_train(x), P = of_train(P) }
end
axle_loads.on_beam { beam = s.modal, v = p.v, axles = axles }

local lengths = {}
for j, tr in ipairs(hslm.trains) do lengths[j] = hslm.length(tr) end
hslm_span.finish(s, of_train(lengths))
