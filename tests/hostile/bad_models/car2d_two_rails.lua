-- A user's mistake: the coach in the vertical plane given a contact on two
-- rails (ttb.contact's rails = ...) instead of one rail line (rail = ...).
local car2d = require "ttb.vehicles.car2d"
local contact = require "ttb.contact"
local p = params { k = { 1e6, "N/m", "stiffness" } }
local ground = { w = function() return 0 end }
local c = contact.hertz { rails = { [1] = ground, [-1] = ground }, k_H = p.k, k_Hz = p.k, b = 0.75 }
car2d.new { front = 10 * t, g = 9.81, contact = c, p = {} }
