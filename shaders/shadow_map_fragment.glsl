// Depth is all a shadow map keeps.
void main()
{
}
