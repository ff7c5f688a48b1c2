# a scenario
