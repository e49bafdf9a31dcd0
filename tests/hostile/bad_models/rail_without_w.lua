-- A user's mistake: a rail without :w(x) (the old deflection protocol).
local contact = require "ttb.contact"
local c = contact.rigid { rail = { deflection = 0 }, g = 9.81 }
