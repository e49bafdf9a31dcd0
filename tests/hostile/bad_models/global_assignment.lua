-- Globals must be declared local: a typo would otherwise pass silently.
local p = params { m = { 1, "kg", "mass" } }
stiffnes = 10
