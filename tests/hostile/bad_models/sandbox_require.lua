-- require loads building blocks by dotted name, never a path.
local evil = require "../../../etc/passwd"
