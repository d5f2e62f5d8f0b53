"""Pixel data between client memory and textures, as Mesa 22.3 (llvmpipe) moves it.

- ``formats``: GL's pixel formats and types, their errors for glTexImage, the internal
  formats and the storage format llvmpipe picks for each (``choose_storage``).
- ``convert``: Mesa's normalized conversions (``_mesa_unorm_to_unorm`` & co.) and the paths
  of ``_mesa_format_convert`` that decide which of them a conversion takes.
- ``unpack``: client bytes under the GL_UNPACK_* state to components (GL 2.1 section 3.6.4),
  and components back into client memory under GL_PACK_* (section 4.3.2).
- ``teximage``: a stored texture level (``StoredLevel``) made by glTexImage, changed by
  glTexSubImage and glCopyTexImage, read by glGetTexImage and by the sampler.
- ``mipmap``: the levels GL_GENERATE_MIPMAP makes of a base level.

Nothing here reads a context: the commands pass the pixel store values they hold. The
client data PyOpenGL hands the GL is ``api/image_data.py``'s.
"""
