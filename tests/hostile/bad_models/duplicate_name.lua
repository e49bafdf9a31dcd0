-- A coordinate with the name of a parameter.
local p = params { x = { 1, "m", "offset" } }
local x = coord("x", "m")
