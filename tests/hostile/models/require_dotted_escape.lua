-- Dots name subfolders of the library (ttb.en1991.hslm); empty parts (a "..")
-- and parts that are not identifiers never reach the file system.
local evil = require "ttb.en1991....etc.passwd"
