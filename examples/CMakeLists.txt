# Example environments and programs. common/ holds what the examples share (CLI, logs, rendering).
udil_add_subdirectories(common toy embedding sweep walker curves)
