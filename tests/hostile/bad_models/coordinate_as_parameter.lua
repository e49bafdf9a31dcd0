-- A coordinate passed where a beam needs a parameter (its length).
local beam = require "ttb.beam"
local p = params { EI = { 1e6, "N m^2", "stiffness" }, mu = { 10, "kg/m", "mass" } }
local y = coord("y", "m")
kinetic(dot(y) ^ 2 / 2)
local b = beam.simply_supported { name = "b", L = y, EI = p.EI, mu = p.mu }
