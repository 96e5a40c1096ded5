# Sources of common/pipeline (explicit list): the pipeline's stages as library calls (segment,
# plan on the chosen handle) and the whole pipeline of one object as one call (segment -> fit ->
# classify -> plan -> verify), shared by `gbc plan` and the services.
target_sources(gbc_common PRIVATE
  segment_mesh.cpp
  plan_on_handle.cpp
  plan_object.cpp
)
