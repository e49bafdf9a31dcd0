-- a bridge file with a backtracking pattern
local s = ("a"):rep(200):find("(.-)(.-)(.-)(.-)(.-)b")
