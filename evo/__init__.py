"""Genetic programming of behaviour trees on DEAP: genome, operators, evaluation, runs, CLI."""
