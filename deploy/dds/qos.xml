<?xml version="1.0" encoding="UTF-8"?>
<!-- gbc endpoint QoS: one data_writer and one data_reader profile per topic, named "<topic>.writer"
     and "<topic>.reader". Every service and tool loads this file (--qos FILE; this one by default)
     before creating its endpoints. The values equal the code defaults of services/dds/endpoint_qos.cpp
     (tests/services/dds/endpoint_qos_test checks it), so editing one without the other fails a test.
     Why these values:
      - RELIABLE; KEEP_LAST depth 1 *per instance*: request_id is the key, so every request is its own
        instance and a burst keeps one sample per request (idl/Common.idl);
      - TRANSIENT_LOCAL on every pipeline topic but GraspResult: a stage started after a request was
        published still serves it; writers unregister an instance once its GraspResult is out;
      - resource limits: memory stays bounded under load (max_instances = unfinished requests kept);
      - PREALLOCATED_WITH_REALLOC: the types are unbounded, PREALLOCATED refuses a real mesh. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <!-- gbc/MeshRequest: a client's unfinished requests (meshes up to ~10 MB each) -->
    <data_writer profile_name="gbc/MeshRequest.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>64</max_samples><max_instances>64</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/MeshRequest.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- gbc/SegmentedMesh: meshes a segmenter keeps until their results are out -->
    <data_writer profile_name="gbc/SegmentedMesh.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>256</max_samples><max_instances>256</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/SegmentedMesh.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- gbc/PartModels: small samples -->
    <data_writer profile_name="gbc/PartModels.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/PartModels.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- gbc/HandleChoice: small samples -->
    <data_writer profile_name="gbc/HandleChoice.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/HandleChoice.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- gbc/GraspResult: small samples; VOLATILE: controllers subscribe before they ask -->
    <data_writer profile_name="gbc/GraspResult.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/GraspResult.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>4096</max_samples><max_instances>4096</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>VOLATILE</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- gbc/ServiceStatus: one instance per service (its latest heartbeat) -->
    <data_writer profile_name="gbc/ServiceStatus.writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1</max_samples><max_instances>1</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>1</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="gbc/ServiceStatus.reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos><max_samples>1024</max_samples><max_instances>1024</max_instances><max_samples_per_instance>1</max_samples_per_instance><allocated_samples>16</allocated_samples></resourceLimitsQos>
      </topic>
      <qos>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <reliability><kind>RELIABLE</kind><max_blocking_time><sec>1</sec><nanosec>0</nanosec></max_blocking_time></reliability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>