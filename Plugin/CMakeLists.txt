# The module is built (and Python-wrapped) by the top level; the plugin adds the client-server
# wrapping and the server-manager XML.
set(affineoctree_server_manager_xmls
  AffineOctreeEncoder.xml
  AffineOctreeDecoder.xml
  AffineOctreeReader.xml
  AffineOctreeWriter.xml
  AffineOctreePieces.xml)
paraview_add_plugin(AffineOctree
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES AffineOctree::Filters
  SERVER_MANAGER_XML ${affineoctree_server_manager_xmls})

# ParaView 5.11's help rules depend on the list of XML files, not on their contents, so an edited
# property's documentation would keep its old help page: make the pages depend on the XMLs.
set(affineoctree_help_folder "${CMAKE_CURRENT_BINARY_DIR}/paraview_help")
if(TARGET AffineOctree_doc)
  add_custom_command(OUTPUT "${affineoctree_help_folder}/AffineOctree_doc.xslt" APPEND
    DEPENDS ${affineoctree_server_manager_xmls})
  add_custom_command(OUTPUT "${affineoctree_help_folder}/AffineOctree.qch" APPEND
    DEPENDS "${affineoctree_help_folder}/AffineOctree_doc.xslt")
endif()
