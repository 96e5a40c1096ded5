# Sources of common/pipeline (explicit list): the whole pipeline of one object as one library call
# (segment -> fit -> classify -> plan -> verify), shared by `gbc plan` and the services.
target_sources(gbc_common PRIVATE
  plan_object.cpp
)
