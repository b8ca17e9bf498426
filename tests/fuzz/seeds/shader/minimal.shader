// minimal synthetic shader script
models/players/test/body
{
	cull disable
	{
		map models/players/test/body.tga
		alphaFunc GE128
		rgbGen lightingDiffuse
		depthWrite
	}
	{
		map $whiteimage
		blendFunc GL_ONE GL_ONE
		tcGen environment
		tcMod scroll 0.1 0.2
		rgbGen wave sin 0 1 0 1
	}
}
models/players/test/anim
{
	{
		animMap 10 a.tga b.tga c.tga
		blendfunc blend
		clampmap x.tga
	}
}
