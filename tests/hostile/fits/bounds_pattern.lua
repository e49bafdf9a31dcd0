model "two_mass_chain"
string.find(string.rep("a", 200), "(.-)(.-)(.-)(.-)(.-)b")
