<?xml version="1.0" encoding="UTF-8" ?>
<!-- Test only: both participants of dds_roundtrip_test live in one process;
     without this Fast DDS would hand samples over in memory and the shared
     memory / UDP transports of the default profile would never be exercised. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
</dds>
