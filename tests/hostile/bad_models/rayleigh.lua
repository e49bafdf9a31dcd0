-- A beam's Rayleigh damping given wrongly, one mistake per value of CASE:
-- 1 an unknown key, 2 both forms, 3 a missing f2, 4 a negative ratio,
-- 5 a zero frequency, 6 not a table.
local beam = require "ttb.beam"
local CASE = arg("CASE", 1, "which mistake")
local p = params { f1 = { 0, "Hz", "a frequency" }, zeta = { -0.02, "1", "a ratio" } }
local damping = ({ { f1 = 2, f2 = 20, zet = 0.02 }, { f1 = 2, f2 = 20, zeta = 0.02, a = 1 },
                   { f1 = 2, zeta = 0.02 }, { f1 = 2, f2 = 20, zeta = p.zeta },
                   { f1 = p.f1, f2 = 20, zeta = 0.02 }, 0.02 })[CASE]
include(beam.simply_supported { name = "b", L = 30, EI = 2e10, mu = 1e4, modes = 2,
                                rayleigh = damping })
