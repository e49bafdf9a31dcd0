-- Model files cannot open files.
local f = io.open("/etc/passwd")
