local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
do local x <close> = setmetatable({}, { __close = function() while true do end end }) end
