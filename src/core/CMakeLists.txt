vc_module(core PUBLIC TBB::tbb PRIVATE hwy::hwy)
