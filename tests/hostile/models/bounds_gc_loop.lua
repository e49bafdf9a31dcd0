local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
setmetatable({}, { __gc = function() while true do end end })
