# PACS access (docs/pacs.md): the servers file, DICOMweb over Qt Network, DIMSE over DCMTK,
# retrieves into a folder, the DICOM SR writer. No widgets.
# pacs_formats: the parsers of untrusted server answers, standard library and Qt Core only,
# so the fuzz build (fuzz/) can link them without DCMTK or Qt Network.
sightline_library(NAME pacs_formats SOURCES
  multipart.cpp          # multipart/related bodies (WADO-RS), streaming
  qido_json.cpp          # QIDO-RS DICOM JSON -> study and series records
  dicom_meta.cpp         # SOP Instance UID from a Part 10 file's meta group
  http_response.cpp      # HTTP/1.1 response framing (length, chunked, until close), streaming
  query.cpp)             # query checks
target_link_libraries(sightline_pacs_formats PUBLIC Qt5::Core)

if(NOT SIGHTLINE_FUZZ)
  sightline_library(NAME pacs SOURCES
    servers_file.cpp     # the servers file (XDG config folder)
    password.cpp         # password from the environment or a prompt
    retrieve_folder.cpp  # temporary names, rename when complete
    transfer_guard.cpp   # a retrieve's deadline and minimum transfer rate
    dcmtk_setup.cpp      # TCP_NODELAY, logger, dictionary
    http_session.cpp     # blocking Qt Network requests with timeout and streaming
    plain_http.cpp       # a streamed GET over a plain socket (WADO-RS over http://)
    dicomweb_client.cpp  # QIDO-RS, WADO-RS, STOW-RS
    dimse_tls.cpp        # DICOM TLS layer from the servers file's "tls"
    dimse_client.cpp     # C-ECHO, C-FIND, C-GET, C-STORE
    client.cpp           # the client for a server's protocol
    sr_writer.cpp        # picks and rulers as a TID 1500 Measurement Report
    sr_reader.cpp)       # measurement reports (ours, other viewers') read back as LPS measurements
  target_link_libraries(sightline_pacs PUBLIC Sightline::pacs_formats Qt5::Core
    PRIVATE Qt5::Network DCMTK::dcmnet DCMTK::dcmtls DCMTK::dcmsr DCMTK::dcmdata DCMTK::oflog)
endif()
