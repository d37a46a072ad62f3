vc_module(scene PUBLIC vc::gl vc::glu vc::shapes vc::io vc::mesh)
