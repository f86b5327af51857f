# engine/net: YARP's wire protocol spoken without the YARP library, on core only. The only layer
# that opens sockets (ARCHITECTURE.md). Threads: readers and port servers run their own.
periskin_add_layer(net
  SOURCES
    bottle.cpp
    bottle_text.cpp
    wire.cpp
    socket.cpp
    name_client.cpp
    name_server.cpp
    connection.cpp
    inbound_connections.cpp
    port.cpp
    remote_reader.cpp
    dumper_log.cpp
    log_playback.cpp
  DEPS core
  PUBLIC_LIBS Threads::Threads)
