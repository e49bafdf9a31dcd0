# The studies ttb ships as products: studies/paper, the paper reproduction.
add_subdirectory(paper)
