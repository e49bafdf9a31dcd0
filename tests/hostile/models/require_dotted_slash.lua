-- A part of a dotted name with a slash in it is not an identifier.
local evil = require "ttb.en1991/../../../../etc/passwd"
