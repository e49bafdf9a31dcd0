-- HSLM-A<j> as coupled vehicles over the span of `ttb check` (docs/check.md,
-- `ttb check --vehicles coupled`), one model per train
-- (models/hslm_coupled.lua calls hslm_coupled.model(j), j its argument TRAIN):
--   the span: ttb.en1991.hslm_span (modal coordinates q_1 .. q_5 of the deck, the
--     modes in use on_i q_i, damping ratio zeta in every mode);
--   the train: ttb.en1991.hslm_train (car bodies and bogies in bounce and pitch on
--     their suspensions, wheelsets following the deck: u_k = w(v t - x_k, t),
--     every mass, inertia, stiffness and damping times mass_scale);
--   the static axle forces: P at every axle as moving forces on the modes in
--     use (ttb.axle_loads), the same list as models/hslm_bridge.lua:
--     Q_i += - on_i sum_k P span(v t - x_k, 0, L) phi_i(v t - x_k),
-- so with mass_scale -> 0 the model is the moving-force model of the train.
-- The axle positions x_k are those of ttb.en1991.hslm; the model refuses to build if
-- the train's wheelsets are anywhere else.
-- Outputs: those of ttb.en1991.hslm_span, and car<k>_acc, the vertical acceleration
-- of car body k at its centre of mass (k = 1 the leading power car).
local hslm_span = require "ttb.en1991.hslm_span"
local hslm_train = require "ttb.en1991.hslm_train"
local axle_loads = require "ttb.axle_loads"
local hslm = require "ttb.en1991.hslm"

local hslm_coupled = {}

function hslm_coupled.model(j)
  local tr = hslm.trains[j] or fail("hslm_coupled: no train " .. tostring(j))
  local s = hslm_span.new()
  local v = s.p.v
  local pv = params {
    mass_scale = { 1, "1", "factor on every vehicle mass, inertia, stiffness and damping" },
  }
  local function behind(x) return v * t - x end -- an axle's distance behind the first
  local made = hslm_train.new {
    train = tr, front = v * t, scale = pv.mass_scale, rail = axle_loads.rail(s.modal, v),
  }
  local positions, axles = hslm.positions(tr), {}
  if #made.axles ~= #positions then fail("hslm_coupled: the train has the wrong number of axles") end
  for k, x in ipairs(made.axles) do
    if value(behind(x)) ~= positions[k] then
      fail(string.format("hslm_coupled: HSLM-%s axle %d at %.17g m, not %.17g m", tr.name, k,
                         value(behind(x)), positions[k]))
    end
    axles[k] = { x = positions[k], P = tr.P }
  end
  axle_loads.on_beam { beam = s.modal, v = v, axles = axles }
  for k, c in ipairs(made.cars) do output("car" .. k .. "_acc", ddot(c.car.y), "m/s^2") end
  hslm_span.finish(s, hslm.length(tr))
end

return hslm_coupled
