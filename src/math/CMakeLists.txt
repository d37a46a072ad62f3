vc_module(math PUBLIC vc::core)
