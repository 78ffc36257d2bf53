# The module is built (and Python-wrapped) by the top level; the plugin adds the client-server
# wrapping and the server-manager XML.
paraview_add_plugin(AffineOctree
  REQUIRED_ON_SERVER
  VERSION "${PROJECT_VERSION}"
  MODULES AffineOctree::Filters
  SERVER_MANAGER_XML
    AffineOctreeEncoder.xml
    AffineOctreeDecoder.xml
    AffineOctreeReader.xml
    AffineOctreeWriter.xml)
