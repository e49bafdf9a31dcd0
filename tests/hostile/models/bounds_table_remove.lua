local p = params { m = { 1, "kg" } }
local x = coord("x", "m")
kinetic(p.m * dot(x)^2 / 2)
local t = setmetatable({}, { __len = function() return 1e15 end })
table.remove(t, 1)
