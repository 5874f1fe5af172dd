"""What turns experience into executors or operators: adaptation agents, ICM, operator learning, reward machines."""
