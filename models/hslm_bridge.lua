-- A simply supported bridge span crossed by the EN 1991-2 HSLM-A trains as
-- moving axle loads (docs/check.md): the model `ttb check` runs, and one that a
-- sweep over trains and speeds needs no regeneration for:
--   ttb sweep hslm_bridge --vary v=40:120:0.5 --vary train=1:10:1
--
-- The span: ttb.en1991.hslm_span (modal coordinates q_1 .. q_5 of the deck, modes
-- switched on by the parameter modes, damping ratio zeta in every mode).
-- Train: parameter train = j selects HSLM-A<j> (ttb.en1991.hslm_axles: axle slot k
-- at x_k behind the first axle with the force P_k). The forces act on the modes in use
-- (ttb.axle_loads):
--   Q_i = - on_i sum_k P_k span(v t - x_k, 0, L) phi_i(v t - x_k).
-- Outputs (ttb.en1991.hslm_span): deflection and acceleration at midspan and the
-- quarter points (downward deflection is negative).
local hslm_span = require "ttb.en1991.hslm_span"
local axle_loads = require "ttb.axle_loads"
local hslm_axles = require "ttb.en1991.hslm_axles"

local s = hslm_span.new()
local p = s.p
local pt = params {
  train = { 1,       "1",     "HSLM-A train (1 to 10)" },
}

axle_loads.on_beam { beam = s.modal, v = p.v, axles = hslm_axles.axles(pt.train) }
hslm_span.finish(s, hslm_axles.length(pt.train))
