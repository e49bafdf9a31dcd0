-- A moving force P over a simply supported beam of finite elements
-- (ttb.fe_track's fe.beam), and the same force standing at midspan: for
-- test_fe_models, against the modal closed form and P L^3 / (48 EI).
local fe = require "ttb.fe_track"
local L = 30
local N = arg("ELEMENTS", 20, "elements of the span")
local p = params { EI = { 2e10, "N m^2" }, mu = { 1e4, "kg/m" }, v = { 30, "m/s" },
                   P = { 1e5, "N" }, P_mid = { 0, "N", "a force standing at midspan" } }
local b = fe.beam { name = "deck", from = 0, to = L, elements = N, EI = p.EI, mu = p.mu }
load(-p.P, b:w(p.v * t))
load(-p.P_mid, b:w(L / 2))
output("mid", b:w(L / 2), "m")
output("mid_acc", ddot(b:w(L / 2)), "m/s^2")
duration(L / p.v)
